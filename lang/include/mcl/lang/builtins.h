// The one signature table of MCL's built-in functions. Overload resolution, hover, completion,
// signature help and inlay hints all read it; nothing else lists the overloads.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace mcl {

// The kind of an argument or expression.
enum class ValueKind : unsigned char {
  Number,     // arithmetic expression
  Bool,       // boolean expression
  Rule,       // upper-case name of a rule
  Model,      // upper-case name of a model
  Anchor,     // Model.anchor
  Alignment,  // Left Right Bottom Top Back Front Center
  ShapeKey,   // lower-case shape key name, not evaluated
  Finish,     // Matte Gloss Metallic Satin
  Error,      // already diagnosed; accepted anywhere to avoid follow-on errors
};
const char* valueKindName(ValueKind kind);  // "number", "bool", "rule name", ...

enum class BuiltinFunction : unsigned char { Container, SnapContainer, Render, Mirror, Shape, Rotate, Finish };

struct BuiltinParam {
  const char* name;  // shown in signature help and inlay hints: "sx", "rule", "model.anchor"
  ValueKind kind;
};

struct BuiltinOverload {
  BuiltinFunction function;
  const char* callee;  // "container"
  std::vector<BuiltinParam> params;
  const char* summary;  // one line for hover and completion
  std::string label() const;  // "container(sx, sy, sz, align, rule)"
};

const std::vector<BuiltinOverload>& builtinOverloads();
// All overloads of `callee` (empty when `callee` is not a rule-body built-in).
const std::vector<const BuiltinOverload*>& overloadsOf(std::string_view callee);
bool isBuiltinCallee(std::string_view callee);

// Functions usable inside expressions: min max clamp abs floor ceil round sqrt pow lerp rand.
struct MathFunction {
  const char* name;
  std::vector<const char*> params;  // all numbers
  const char* summary;
};
const std::vector<MathFunction>& mathFunctions();
const MathFunction* findMathFunction(std::string_view name);

// Left Right Bottom Top Back Front Center → axis (0 x, 1 y, 2 z, -1 Center) and side (see ast::Call::align).
struct AlignmentName {
  const char* name;
  int axis;
  int side;
};
const std::vector<AlignmentName>& alignmentNames();
const AlignmentName* findAlignment(std::string_view name);

// The named finishes of `finish(Name)` and what each stands for: the paint's roughness,
// metalness and clearcoat, each in [0, 1] (docs/language.md, "finish").
struct FinishName {
  const char* name;
  double roughness, metalness, clearcoat;
};
const std::vector<FinishName>& finishNames();
const FinishName* findFinishName(std::string_view name);
// The callees that are built-ins only where an item starts with them followed by '(' (elsewhere
// they are ordinary names, as in MCL 1.1): `rotate`, `finish`.
bool isContextualCallee(std::string_view callee);

// Fields after `parent.`
const std::vector<const char*>& parentFields();  // width height length

}  // namespace mcl
