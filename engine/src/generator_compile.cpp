// Analysed program → CompiledData: rules, items and calls in flat arrays, expressions as a small
// stack bytecode, names resolved to indices. Built once; generation only reads it.
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "generator_internal.h"
#include "generator_materials.h"

namespace mcl::engine {
namespace {

class Compiler {
 public:
  Compiler(const Program& program, const PartSource& parts, std::vector<Diagnostic>& diagnostics)
      : program_(program), parts_(parts), diagnostics_(diagnostics) {}

  std::unique_ptr<CompiledData> run() {
    data_ = std::make_unique<CompiledData>();
    mapDeclarationsToFiles();
    compileAttributes();
    compileModelsAndRules();
    if (failed_) return nullptr;
    return std::move(data_);
  }

 private:
  void error(Code code, SourceLocation where, std::string message) {
    diagnostics_.push_back(makeDiagnostic(code, where, std::move(message)));
    failed_ = true;
  }

  void mapDeclarationsToFiles() {
    for (std::size_t f = 0; f < program_.trees.size(); ++f)
      for (const auto& decl : program_.trees[f].decls) fileOf_[decl.get()] = program_.trees[f].file;
  }

  FileId fileOfDecl(const ast::Decl* decl) const {
    const auto it = fileOf_.find(decl);
    return it == fileOf_.end() ? kNoFile : it->second;
  }

  // Declared attributes in symbol order, then the built-ins left undeclared, then shape keys
  // by name: the order the editor's panel shows them in.
  void compileAttributes() {
    std::vector<SymbolId> declared, builtIn, shapeKeys;
    for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
      const Symbol& s = program_.symbols[id];
      if (s.kind != SymbolKind::Attribute) continue;
      (s.origin == AttrOrigin::Declared ? declared : s.origin == AttrOrigin::BuiltIn ? builtIn : shapeKeys).push_back(id);
    }
    // Declared ones in source order (the analysis may list redeclared built-ins first).
    std::stable_sort(declared.begin(), declared.end(), [&](SymbolId a, SymbolId b) {
      const SourceLocation& x = program_.symbols[a].definition;
      const SourceLocation& y = program_.symbols[b].definition;
      return x.file != y.file ? x.file < y.file : x.range.begin < y.range.begin;
    });
    std::sort(shapeKeys.begin(), shapeKeys.end(),
              [&](SymbolId a, SymbolId b) { return program_.symbols[a].name < program_.symbols[b].name; });
    slotOfSymbol_.assign(program_.symbols.size(), kNone);
    for (const auto* group : {&declared, &builtIn, &shapeKeys})
      for (SymbolId id : *group) {
        const Symbol& s = program_.symbols[id];
        AttributeSlot slot;
        slot.name = s.name;
        slot.type = s.type;
        slot.origin = s.origin;
        slot.hasRange = s.hasRange;
        slot.min = s.min;
        slot.max = s.max;
        slot.defaultValue = s.defaultValue;
        slot.enumValues = s.enumValues;
        slot.definition = s.definition;
        if (s.decl) slot.doc = s.decl->doc;
        slotOfSymbol_[id] = static_cast<std::uint32_t>(data_->attributes.size());
        data_->attributes.push_back(std::move(slot));
      }
    for (const char* name : {"width", "height", "length"}) {
      const SymbolId id = program_.lookup(SymbolKind::Attribute, name);
      std::uint32_t slot = id == kNoSymbol ? kNone : slotOfSymbol_[id];
      if (slot == kNone) {  // the analysis always defines them; keep the spec's defaults if not
        AttributeSlot fallback;
        fallback.name = name;
        fallback.origin = AttrOrigin::BuiltIn;
        fallback.defaultValue = name[0] == 'w' ? 1.8 : name[0] == 'h' ? 1.5 : 4.2;
        slot = static_cast<std::uint32_t>(data_->attributes.size());
        data_->attributes.push_back(std::move(fallback));
      }
      data_->sizeSlots[name[0] == 'w' ? 0 : name[0] == 'h' ? 1 : 2] = slot;
    }
    const SymbolId wear = program_.lookup(SymbolKind::Attribute, "wear");
    data_->wearSlot = wear == kNoSymbol ? kNone : slotOfSymbol_[wear];
  }

  std::uint32_t shapeKeyId(const std::string& name) {
    const auto it = keyIds_.find(name);
    if (it != keyIds_.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(data_->shapeKeys.size());
    CompiledShapeKey key;
    key.name = name;
    const SymbolId attr = program_.lookup(SymbolKind::Attribute, name);
    key.attributeSlot = attr == kNoSymbol ? kNone : slotOfSymbol_[attr];
    data_->shapeKeys.push_back(std::move(key));
    keyIds_.emplace(name, id);
    return id;
  }

  std::uint32_t modelIndex(SymbolId symbol, SourceLocation use) {
    const auto it = modelOfSymbol_.find(symbol);
    if (it != modelOfSymbol_.end()) return it->second;
    const Symbol& s = program_.symbols.at(symbol);
    CompiledModel model;
    model.name = s.name;
    std::string why;
    model.part = parts_ ? parts_(s.resolvedPath, why) : nullptr;
    if (!model.part)
      error(codes::PartNotLoadable, s.definition.file == kNoFile ? use : s.definition,
            "model " + s.name + ": part " + s.resolvedPath + " cannot be loaded" + (why.empty() ? "" : ": " + why));
    else
      describeVertices(model);
    const auto index = static_cast<std::uint32_t>(data_->models.size());
    data_->models.push_back(std::move(model));
    modelOfSymbol_.emplace(symbol, index);
    return index;
  }

  void describeVertices(CompiledModel& model) {
    const Part& part = *model.part;
    for (const ShapeKey& key : part.shapeKeys) model.keyIds.push_back(shapeKeyId(key.name));
    const std::size_t n = part.positions.size();
    model.paint.assign(n, Paint::Other);
    if (part.colors.size() == n)
      for (std::size_t v = 0; v < n; ++v) {
        const glm::vec4& c = part.colors[v];
        if (c.r >= kWhite && c.g >= kWhite && c.b >= kWhite) model.paint[v] = Paint::White;
        else if (c.r <= kBlack && c.g <= kBlack && c.b <= kBlack) model.paint[v] = Paint::Black;
      }
    else
      model.paint.assign(n, Paint::White);  // an unpainted part counts as painted white
    model.surface = describeSurfaces(part);
    // Only paint surfaces take the paint layer's colours; the others keep theirs.
    for (std::size_t v = 0; v < n; ++v)
      if (model.surface.vertexClass[v] != MaterialClass::Paint) model.paint[v] = Paint::Other;
    model.unitNormals = part.normals.size() == n;
    for (const glm::vec3& normal : part.normals)
      model.unitNormals = model.unitNormals && std::fabs(glm::dot(normal, normal) - 1.0f) < 1e-5f;
  }

  // Paint-layer white and black, with room for 8-bit rounding in the exporter.
  static constexpr float kWhite = 0.99f, kBlack = 0.01f;

  void compileModelsAndRules() {
    // In declaration order, not by symbol id: a patched analysis keeps ids where a fresh one
    // numbers them anew, and what is compiled in which order (rule and model indices, rand()
    // sites and so the numbers drawn) must not depend on how the program was analysed.
    std::vector<SymbolId> rules;
    for (SymbolId id = 0; id < program_.symbols.size(); ++id)
      if (program_.symbols[id].kind == SymbolKind::Rule && program_.symbols[id].decl) rules.push_back(id);
    std::sort(rules.begin(), rules.end(), [&](SymbolId a, SymbolId b) {
      const SourceLocation& x = program_.symbols[a].definition;
      const SourceLocation& y = program_.symbols[b].definition;
      return x.file != y.file ? x.file < y.file : x.range.begin < y.range.begin;
    });
    // Rules first get their indices, so calls can refer to rules compiled later.
    for (const SymbolId id : rules) {
      const Symbol& s = program_.symbols[id];
      CompiledRule rule;
      rule.name = s.name;
      rule.nameLocation = s.definition;
      rule.declaration = {fileOfDecl(s.decl), s.decl->range};
      ruleOfSymbol_[id] = static_cast<std::uint32_t>(data_->rules.size());
      data_->rules.push_back(std::move(rule));
    }
    if (program_.start == kNoSymbol || !ruleOfSymbol_.count(program_.start)) {
      error(codes::ProgramHasErrors, {program_.files.empty() ? kNoFile : FileId{0}, {}}, "the program has no start rule");
      return;
    }
    data_->startRule = ruleOfSymbol_[program_.start];
    if (program_.startDecl) data_->startLocation = {fileOfDecl(program_.startDecl), program_.startDecl->range};
    else data_->startLocation = data_->rules[data_->startRule].nameLocation;

    for (const SymbolId id : rules) {
      const auto found = ruleOfSymbol_.find(id);
      if (found == ruleOfSymbol_.end()) continue;
      const auto* decl = ast::as<ast::RuleDecl>(*program_.symbols[id].decl);
      if (!decl) continue;
      const FileId file = fileOfDecl(decl);
      CompiledRule& rule = data_->rules[found->second];
      rule.firstItem = static_cast<std::uint32_t>(data_->items.size());
      for (const ast::Item& item : decl->items) {
        CompiledItem compiled;
        compiled.condition = item.condition ? compileExpr(*item.condition, file) : kNone;
        compiled.then = compileBranch(item.then, file);
        if (item.otherwise) {
          compiled.hasOtherwise = true;
          compiled.otherwise = compileBranch(*item.otherwise, file);
        }
        data_->items.push_back(std::move(compiled));
      }
      data_->rules[found->second].itemCount = static_cast<std::uint32_t>(data_->items.size()) - rule.firstItem;
    }
  }

  CompiledCall compileBranch(const ast::Branch& branch, FileId file) {
    const ast::Call& call = branch.call;
    CompiledCall out;
    out.location = {file, call.range};
    out.quantity = branch.quantity ? compileExpr(*branch.quantity, file) : kNone;
    if (!call.overload) {
      error(codes::ProgramHasErrors, out.location, "call to " + call.callee + " was not resolved");
      return out;
    }
    out.function = call.overload->function;
    for (int axis = 0; axis < 3; ++axis) out.align[axis] = call.align[axis];
    if (call.rule != kNoSymbol) {
      const auto it = ruleOfSymbol_.find(call.rule);
      if (it == ruleOfSymbol_.end()) error(codes::ProgramHasErrors, out.location, "unknown rule in " + call.callee);
      else out.rule = it->second;
    }
    if (call.model != kNoSymbol) out.model = modelIndex(call.model, out.location);
    if (call.modelParameter != ast::kNoIndex) out.modelParameter = call.modelParameter;
    compileArguments(call, file, out);
    out.anchor = call.anchor;
    int scaleArg = 0, finishArg = 0;
    const auto& params = call.overload->params;
    for (std::size_t i = 0; i < params.size() && i < call.args.size(); ++i) {
      const ast::Expr& arg = *call.args[i];
      switch (params[i].kind) {
        case ValueKind::Number:
          if (out.function == BuiltinFunction::Shape) out.shapeValue = compileExpr(arg, file);
          else if (out.function == BuiltinFunction::Rotate) out.angles[params.size() == 2 ? 1 : scaleArg++] = compileExpr(arg, file);
          else if (out.function == BuiltinFunction::Finish) out.finishValues[finishArg++] = compileExpr(arg, file);
          else if (scaleArg < 3) out.scale[scaleArg++] = compileExpr(arg, file);
          break;
        case ValueKind::Finish:
          if (const FinishName* named = findFinishName(arg.name))
            out.namedFinish = static_cast<std::uint32_t>(named - finishNames().data());
          break;
        case ValueKind::ShapeKey: out.shapeKey = shapeKeyId(arg.name); break;
        default: break;  // rule, model, anchor and alignment names were resolved by the analysis
      }
    }
    if (out.function == BuiltinFunction::Finish && out.namedFinish == kNone && finishArg < 2)
      error(codes::ProgramHasErrors, out.location, "finish() needs a finish name or its values");
    if (out.function == BuiltinFunction::Shape && (out.shapeKey == kNone || out.shapeValue == kNone))
      error(codes::ProgramHasErrors, out.location, "shape() needs a key and a value");
    return out;
  }

  // The arguments of the rule the call names (1.2): by position, as its parameters declare them.
  void compileArguments(const ast::Call& call, FileId file, CompiledCall& out) {
    if (call.ruleArg >= call.args.size() || call.rule == kNoSymbol) return;
    const ast::Expr& named = *call.args[call.ruleArg];
    const auto* decl = ast::as<ast::RuleDecl>(*program_.symbols[call.rule].decl);
    if (named.kind != ast::ExprKind::Call || !decl) return;
    if (named.operands.size() != decl->params.size()) {
      error(codes::ProgramHasErrors, out.location, "rule " + decl->name + " called with the wrong number of arguments");
      return;
    }
    out.firstArgument = static_cast<std::uint32_t>(data_->arguments.size());
    out.argumentCount = static_cast<std::uint32_t>(named.operands.size());
    for (std::size_t i = 0; i < named.operands.size(); ++i) {
      const ast::Expr& operand = *named.operands[i];
      CompiledArgument argument;
      if (decl->params[i].type != ast::ParamType::Model) {
        argument.expr = compileExpr(operand, file);
        argument.whole = decl->params[i].type == ast::ParamType::Int;
      } else if (operand.role == ast::VariableRole::Parameter) {
        argument.modelParameter = operand.parameter;
      } else if (operand.symbol != kNoSymbol) {
        argument.model = modelIndex(operand.symbol, {file, operand.range()});
      } else {
        error(codes::ProgramHasErrors, {file, operand.range()}, "model argument was not resolved");
      }
      data_->arguments.push_back(argument);
    }
  }

  // Appends the bytecode of `expr`; returns the expression's index in data_->exprs.
  std::uint32_t compileExpr(const ast::Expr& expr, FileId file) {
    CompiledExpr compiled;
    compiled.begin = static_cast<std::uint32_t>(data_->code.size());
    compiled.location = {file, expr.range()};
    int depth = 0, maxDepth = 0;
    emit(expr, file, depth, maxDepth);
    compiled.end = static_cast<std::uint32_t>(data_->code.size());
    data_->maxStack = std::max<std::uint32_t>(data_->maxStack, static_cast<std::uint32_t>(maxDepth));
    data_->exprs.push_back(compiled);
    return static_cast<std::uint32_t>(data_->exprs.size() - 1);
  }

  void push(Op op, int& depth, int& maxDepth, double value = 0, std::uint32_t arg = 0, int pops = 0) {
    data_->code.push_back({op, arg, value});
    depth += 1 - pops;
    maxDepth = std::max(maxDepth, depth);
  }

  void emit(const ast::Expr& e, FileId file, int& depth, int& maxDepth) {
    using K = ast::ExprKind;
    switch (e.kind) {
      case K::Number: push(Op::Const, depth, maxDepth, e.number); return;
      case K::Bool: push(Op::Const, depth, maxDepth, e.boolean ? 1 : 0); return;
      case K::Variable:
        switch (e.role) {
          case ast::VariableRole::Attribute: {
            const std::uint32_t slot = e.symbol < slotOfSymbol_.size() ? slotOfSymbol_[e.symbol] : kNone;
            if (slot == kNone) break;
            push(Op::Attribute, depth, maxDepth, 0, slot);
            return;
          }
          case ast::VariableRole::Index: push(Op::Index, depth, maxDepth); return;
          case ast::VariableRole::Parameter: push(Op::Parameter, depth, maxDepth, 0, e.parameter); return;
          case ast::VariableRole::EnumValue: push(Op::Const, depth, maxDepth, e.enumValue); return;
          case ast::VariableRole::Count: push(Op::Count, depth, maxDepth); return;
          default: break;
        }
        break;
      case K::ParentField: {
        const int axis = e.member == "width" ? 0 : e.member == "height" ? 1 : e.member == "length" ? 2 : -1;
        if (axis < 0) break;
        push(Op::Parent, depth, maxDepth, 0, static_cast<std::uint32_t>(axis));
        return;
      }
      case K::Unary:
        if (e.operands.size() != 1 || !e.operands[0]) break;
        emit(*e.operands[0], file, depth, maxDepth);
        push(e.unaryOp == ast::UnaryOp::Negate ? Op::Negate : Op::Not, depth, maxDepth, 0, 0, 1);
        return;
      case K::Binary: {
        if (e.operands.size() != 2 || !e.operands[0] || !e.operands[1]) break;
        emit(*e.operands[0], file, depth, maxDepth);
        emit(*e.operands[1], file, depth, maxDepth);
        push(binaryOp(e.binaryOp), depth, maxDepth, 0, 0, 2);
        return;
      }
      case K::Call: {
        const Op op = mathOp(e.name);
        const int arity = mathArity(op);
        if (arity < 0 || static_cast<int>(e.operands.size()) != arity) break;
        for (const auto& operand : e.operands) {
          if (!operand) break;
          emit(*operand, file, depth, maxDepth);
        }
        const std::uint32_t site = op == Op::Rand ? data_->randSites++ : 0;
        push(op, depth, maxDepth, 0, site, arity);
        return;
      }
      default: break;
    }
    error(codes::ProgramHasErrors, {file, e.range()}, "expression cannot be evaluated");
    push(Op::Const, depth, maxDepth, 0);
  }

  static Op binaryOp(ast::BinaryOp op) {
    using B = ast::BinaryOp;
    switch (op) {
      case B::Or: return Op::Or;
      case B::And: return Op::And;
      case B::Less: return Op::Less;
      case B::LessEqual: return Op::LessEqual;
      case B::Greater: return Op::Greater;
      case B::GreaterEqual: return Op::GreaterEqual;
      case B::Equal: return Op::Equal;
      case B::NotEqual: return Op::NotEqual;
      case B::Add: return Op::Add;
      case B::Subtract: return Op::Subtract;
      case B::Multiply: return Op::Multiply;
      case B::Divide: return Op::Divide;
      case B::Modulo: return Op::Modulo;
    }
    return Op::Add;
  }

  static Op mathOp(const std::string& name) {
    static const std::map<std::string, Op> ops = {
        {"min", Op::Min},     {"max", Op::Max},     {"clamp", Op::Clamp}, {"abs", Op::Abs},
        {"floor", Op::Floor}, {"ceil", Op::Ceil},   {"round", Op::Round}, {"sqrt", Op::Sqrt},
        {"pow", Op::Pow},     {"lerp", Op::Lerp},   {"rand", Op::Rand}};
    const auto it = ops.find(name);
    return it == ops.end() ? Op::Const : it->second;
  }

  static int mathArity(Op op) {
    switch (op) {
      case Op::Abs: case Op::Floor: case Op::Ceil: case Op::Round: case Op::Sqrt: return 1;
      case Op::Min: case Op::Max: case Op::Pow: case Op::Rand: return 2;
      case Op::Clamp: case Op::Lerp: return 3;
      default: return -1;
    }
  }

  const Program& program_;
  const PartSource& parts_;
  std::vector<Diagnostic>& diagnostics_;
  std::unique_ptr<CompiledData> data_;
  bool failed_ = false;
  std::unordered_map<const ast::Decl*, FileId> fileOf_;
  std::vector<std::uint32_t> slotOfSymbol_;
  std::unordered_map<SymbolId, std::uint32_t> ruleOfSymbol_;
  std::unordered_map<SymbolId, std::uint32_t> modelOfSymbol_;
  std::unordered_map<std::string, std::uint32_t> keyIds_;
};

}  // namespace

std::shared_ptr<const CompiledProgram> CompiledProgram::compile(const Program& program, const PartSource& parts,
                                                                std::vector<Diagnostic>& diagnostics) {
  if (program.hasErrors()) {
    diagnostics.push_back(makeDiagnostic(codes::ProgramHasErrors, program.files.empty() ? SourceLocation{} : SourceLocation{FileId{0}, {}},
                                         "the program has errors; nothing is generated until they are fixed"));
    return nullptr;
  }
  auto data = Compiler(program, parts, diagnostics).run();
  if (!data) return nullptr;
  return std::make_shared<CompiledProgram>(program, std::move(data));
}

CompiledProgram::CompiledProgram(const Program& program, std::unique_ptr<CompiledData> data)
    : program_(&program), data_(std::move(data)) {}
CompiledProgram::~CompiledProgram() = default;

const std::vector<AttributeSlot>& CompiledProgram::attributes() const { return data_->attributes; }

}  // namespace mcl::engine
