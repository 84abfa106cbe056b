#include "mcl/lang/builtins.h"

#include <algorithm>

namespace mcl {

const char* valueKindName(ValueKind kind) {
  switch (kind) {
    case ValueKind::Number: return "number";
    case ValueKind::Bool: return "bool";
    case ValueKind::Rule: return "rule name";
    case ValueKind::Model: return "model name";
    case ValueKind::Anchor: return "Model.anchor";
    case ValueKind::Alignment: return "alignment";
    case ValueKind::ShapeKey: return "shape key name";
    case ValueKind::Finish: return "finish name";
    case ValueKind::Error: return "error";
  }
  return "?";
}

std::string BuiltinOverload::label() const {
  std::string text = callee;
  text += '(';
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) text += ", ";
    text += params[i].name;
  }
  text += ')';
  return text;
}

namespace {

std::vector<BuiltinOverload> makeOverloads() {
  using K = ValueKind;
  const BuiltinParam sx{"sx", K::Number}, sy{"sy", K::Number}, sz{"sz", K::Number};
  const BuiltinParam rule{"rule", K::Rule};
  const BuiltinParam a1{"align1", K::Alignment}, a2{"align2", K::Alignment}, a3{"align3", K::Alignment};
  const char* containerSummary =
      "Creates a child container and runs `rule` in it; sizes are factors of the parent's size, "
      "alignment names place it inside the parent.";
  const char* snapSummary =
      "Creates a child container whose origin is an anchor of a model rendered in this container "
      "or an ancestor, and runs `rule` in it.";
  std::vector<BuiltinOverload> table;
  // Scaled forms first: the thesis wrote them, and ties between equally good overloads resolve to
  // the earlier entry.
  table.push_back({BuiltinFunction::Container, "container", {sx, sy, sz, rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {sx, sy, sz, a1, rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {sx, sy, sz, a1, a2, rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {sx, sy, sz, a1, a2, a3, rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {a1, rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {a1, a2, rule}, containerSummary});
  table.push_back({BuiltinFunction::Container, "container", {a1, a2, a3, rule}, containerSummary});
  const BuiltinParam anchor{"model.anchor", K::Anchor};
  table.push_back({BuiltinFunction::SnapContainer, "snap_container", {sx, sy, sz, anchor, rule}, snapSummary});
  table.push_back({BuiltinFunction::SnapContainer, "snap_container", {anchor, rule}, snapSummary});
  table.push_back({BuiltinFunction::Render, "render", {{"model", K::Model}},
                   "Draws the model part at this container's origin, scaled by its scale."});
  table.push_back({BuiltinFunction::Mirror, "mirror", {rule},
                   "Creates a child container mirrored left to right (x -> -x) and runs `rule` in it."});
  table.push_back({BuiltinFunction::Shape, "shape", {{"key", K::ShapeKey}, {"weight", K::Number}},
                   "Sets shape key `key` to `weight` for every part rendered in this container's subtree."});
  // 1.2. `rotate` is no keyword: an item `rotate(...)` is this call (docs/language.md).
  const char* rotateSummary =
      "Creates a child container rotated about this container's origin (degrees; yaw about +Y turns +Z "
      "towards +X) and runs `rule` in it.";
  table.push_back({BuiltinFunction::Rotate, "rotate", {{"yaw", K::Number}, rule}, rotateSummary});
  table.push_back({BuiltinFunction::Rotate, "rotate", {{"pitch", K::Number}, {"yaw", K::Number}, {"roll", K::Number}, rule},
                   rotateSummary});
  const char* finishSummary =
      "Sets the paint's finish for every part rendered in this container's subtree: a name (Matte, Gloss, "
      "Metallic, Satin) or roughness, metalness and clearcoat in [0, 1].";
  const BuiltinParam roughness{"roughness", K::Number}, metalness{"metalness", K::Number};
  table.push_back({BuiltinFunction::Finish, "finish", {{"finish", K::Finish}}, finishSummary});
  table.push_back({BuiltinFunction::Finish, "finish", {roughness, metalness}, finishSummary});
  table.push_back({BuiltinFunction::Finish, "finish", {roughness, metalness, {"clearcoat", K::Number}}, finishSummary});
  return table;
}

}  // namespace

const std::vector<BuiltinOverload>& builtinOverloads() {
  static const std::vector<BuiltinOverload> table = makeOverloads();
  return table;
}

const std::vector<const BuiltinOverload*>& overloadsOf(std::string_view callee) {
  // Built once: overload resolution asks for every call of every rule.
  static const auto byCallee = [] {
    std::vector<std::pair<std::string_view, std::vector<const BuiltinOverload*>>> table;
    for (const auto& overload : builtinOverloads()) {
      auto it = std::find_if(table.begin(), table.end(), [&](const auto& e) { return e.first == overload.callee; });
      if (it == table.end()) it = table.insert(table.end(), {overload.callee, {}});
      it->second.push_back(&overload);
    }
    return table;
  }();
  static const std::vector<const BuiltinOverload*> none;
  for (const auto& [name, overloads] : byCallee)
    if (name == callee) return overloads;
  return none;
}

bool isBuiltinCallee(std::string_view callee) {
  for (const auto& overload : builtinOverloads())
    if (callee == overload.callee) return true;
  return false;
}

const std::vector<MathFunction>& mathFunctions() {
  static const std::vector<MathFunction> table = {
      {"min", {"a", "b"}, "The smaller of a and b."},
      {"max", {"a", "b"}, "The larger of a and b."},
      {"clamp", {"x", "low", "high"}, "x limited to [low, high]."},
      {"abs", {"x"}, "The absolute value of x."},
      {"floor", {"x"}, "The largest whole number not above x."},
      {"ceil", {"x"}, "The smallest whole number not below x."},
      {"round", {"x"}, "x rounded to the nearest whole number (halves away from zero)."},
      {"sqrt", {"x"}, "The square root of x."},
      {"pow", {"x", "y"}, "x raised to the power y."},
      {"lerp", {"a", "b", "t"}, "a + (b - a) * t."},
      {"rand", {"a", "b"},
       "A uniform random number in [a, b), fixed for a given generation seed and call site."},
  };
  return table;
}

const MathFunction* findMathFunction(std::string_view name) {
  for (const auto& function : mathFunctions())
    if (name == function.name) return &function;
  return nullptr;
}

const std::vector<AlignmentName>& alignmentNames() {
  static const std::vector<AlignmentName> table = {
      {"Left", 0, +1}, {"Right", 0, -1}, {"Bottom", 1, -1}, {"Top", 1, +1},
      {"Back", 2, -1}, {"Front", 2, +1}, {"Center", -1, 0},
  };
  return table;
}

const AlignmentName* findAlignment(std::string_view name) {
  for (const auto& alignment : alignmentNames())
    if (name == alignment.name) return &alignment;
  return nullptr;
}

const std::vector<FinishName>& finishNames() {
  // Car paint is a dielectric base under a clear lacquer; metallic paint's flakes are
  // approximated by a metalness of about a half under the full clearcoat.
  static const std::vector<FinishName> table = {
      {"Gloss", 0.35, 0.0, 1.0},
      {"Satin", 0.5, 0.0, 0.3},
      {"Matte", 0.85, 0.0, 0.0},
      {"Metallic", 0.4, 0.6, 1.0},
  };
  return table;
}

const FinishName* findFinishName(std::string_view name) {
  for (const auto& finish : finishNames())
    if (name == finish.name) return &finish;
  return nullptr;
}

bool isContextualCallee(std::string_view callee) { return callee == "rotate" || callee == "finish"; }

const std::vector<const char*>& parentFields() {
  static const std::vector<const char*> fields = {"width", "height", "length"};
  return fields;
}

}  // namespace mcl
