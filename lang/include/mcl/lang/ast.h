// The typed syntax tree of one MCL file. Every node and every name carries its exact byte range.
// Fields under "resolved by analysis" are filled by mcl::analyze(); the parser leaves them empty.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcl/lang/source.h"

namespace mcl {

using SymbolId = std::uint32_t;
inline constexpr SymbolId kNoSymbol = ~SymbolId{0};
struct BuiltinOverload;
struct MathFunction;

namespace ast {

enum class ExprKind : std::uint8_t {
  Number,       // 12, 0.5, .5, 1e-3
  Bool,         // true, false
  Variable,     // attribute, shape key, index, count (lower-case name)
  Name,         // Rule, Model, alignment (upper-case name)
  Anchor,       // Model.anchor        name = model (or a model parameter), member = anchor
  ParentField,  // parent.width        member = field
  Unary,        // -x, not x           operands[0]
  Binary,       // a + b               operands[0], operands[1]
  Call,         // min(a, b)           name = function, operands = arguments; Rule(args) (1.2) as a rule argument
  Error,        // what a syntax error left behind; never reported twice
};

enum class UnaryOp : std::uint8_t { Negate, Not };
enum class BinaryOp : std::uint8_t {
  Or, And, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual,
  Add, Subtract, Multiply, Divide, Modulo,
};
const char* opSpelling(BinaryOp op);
const char* opSpelling(UnaryOp op);

// What a Variable expression names, once resolved.
// 1.2: Parameter (a parameter of the enclosing rule, `parameter` says which) and EnumValue (a
// value of the enum attribute `symbol`, compared with it; `enumValue` says which).
enum class VariableRole : std::uint8_t { Unresolved, Attribute, Index, Count, ShapeKeyName, Parameter, EnumValue };
inline constexpr std::uint32_t kNoIndex = ~std::uint32_t{0};

// An expression's ranges are byte offsets into the file, read through range() and its kin. Once
// its declaration is anchored (anchorNodes), they are stored relative to the declaration's
// `nodeBase`: a declaration moved by an edit then moves by one number, whatever its size.
// An empty range {0, 0} is one the node does not have, and stays {0, 0}.
struct Expr {
  ExprKind kind = ExprKind::Error;
  UnaryOp unaryOp = UnaryOp::Negate;
  BinaryOp binaryOp = BinaryOp::Add;
  bool boolean = false;  // Bool (beside the other single bytes, where the node has room)

 private:
  TextRange range_;
  TextRange nameRange_;
  TextRange memberRange_;
  TextRange opRange_;
  const std::uint32_t* base_ = nullptr;  // the declaration's nodeBase once anchored

 public:
  TextRange range() const { return placed(range_); }
  TextRange nameRange() const { return placed(nameRange_); }
  TextRange memberRange() const { return placed(memberRange_); }
  TextRange opRange() const { return placed(opRange_); }  // the operator token of Unary and Binary
  // The setters are the parser's: they take file offsets, before the node is anchored.
  void setRange(TextRange r) { range_ = stored(r); }
  void setNameRange(TextRange r) { nameRange_ = stored(r); }
  void setMemberRange(TextRange r) { memberRange_ = stored(r); }
  void setOpRange(TextRange r) { opRange_ = stored(r); }
  // Makes the ranges relative to `*base` (a declaration's nodeBase), which must be 0 now.
  void anchorTo(const std::uint32_t* base) { base_ = base; }

  std::vector<std::unique_ptr<Expr>> operands;
  double number = 0;     // Number
  std::string name;      // Variable, Name, Anchor (model), Call (function)
  std::string member;    // Anchor (anchor name), ParentField (width|height|length)

  // Resolved by analysis.
  VariableRole role = VariableRole::Unresolved;
  SymbolId symbol = kNoSymbol;               // attribute (Variable), rule or model (Name, Anchor, rule Call)
  const MathFunction* function = nullptr;    // Call
  std::uint32_t parameter = kNoIndex;        // role Parameter, or an Anchor on a model parameter
  std::uint32_t enumValue = kNoIndex;        // role EnumValue

 private:
  TextRange placed(TextRange r) const {
    if (!base_ || (r.begin | r.end) == 0) return r;
    return {r.begin + *base_, r.end + *base_};
  }
  TextRange stored(TextRange r) const {
    if (!base_ || (r.begin | r.end) == 0) return r;
    return {r.begin - *base_, r.end - *base_};
  }
};

// A built-in call in a rule body: container, snap_container, render, mirror, shape.
struct Call {
  std::string callee;
  TextRange calleeRange;
  TextRange range;      // callee through ')'
  TextRange argsRange;  // '(' through ')'
  std::vector<std::unique_ptr<Expr>> args;

  // Resolved by analysis.
  const BuiltinOverload* overload = nullptr;
  SymbolId rule = kNoSymbol;   // the rule the call invokes, if any
  SymbolId model = kNoSymbol;  // render(Model) / snap_container(Model.anchor, ...)
  // 1.2: render(cabin) / snap_container(cabin.anchor, ...) with a model parameter of the rule
  // whose body holds the call (then `model` is kNoSymbol): the parameter's index.
  std::uint32_t modelParameter = kNoIndex;
  std::uint32_t ruleArg = kNoIndex;  // the argument that names the rule (a Name or a Call), if any
  std::string anchor;          // snap_container: anchor name
  // Alignment per axis (x, y, z) in MCL's frame (+X left, +Y up, +Z front): -1 towards the
  // negative end, 0 centred, +1 towards the positive end. Left = +1 on x, Right = -1,
  // Bottom = -1 on y, Top = +1, Back = -1 on z, Front = +1.
  std::int8_t align[3] = {0, 0, 0};
  std::uint8_t firstAlignArg = 0, alignCount = 0;  // argument positions of the alignment names
};

struct Branch {
  Call call;
  std::unique_ptr<Expr> quantity;  // `* n`, may be null
  TextRange range;
};

// `[cond ?] call [* n] [: call [* m]]`
struct Item {
  std::unique_ptr<Expr> condition;  // may be null
  Branch then;
  std::optional<Branch> otherwise;
  TextRange range;
};

enum class DeclKind : std::uint8_t { Attr, Model, Include, Start, Rule };
enum class AttrType : std::uint8_t { Int, Float, Bool, Enum };
const char* attrTypeName(AttrType type);
enum class ParamType : std::uint8_t { Int, Float, Bool, Model };
const char* paramTypeName(ParamType type);

struct Decl {
  DeclKind kind;
  // What the ranges of its expressions are relative to, once anchored (see Expr): how far the
  // declaration has moved since it was parsed, modulo 2^32. (Placed where the layout has room.)
  bool nodesAnchored = false;
  TextRange range;  // first token through ';' (or as far as the parser got)
  std::uint32_t nodeBase = 0;
  std::string name;
  TextRange nameRange;
  std::string doc;  // text of the `//` or `/* */` comment block directly above, markers removed
  explicit Decl(DeclKind k) : kind(k) {}
  virtual ~Decl() = default;
};

struct AttrDecl : Decl {
  AttrType type = AttrType::Float;
  TextRange typeRange;
  TextRange argsRange;  // '(' through ')', empty when there is no argument list
  std::vector<std::unique_ptr<Expr>> args;  // min, max[, default], the bool default, or the enum's values
  TextRange assignRange;                    // 1.2: the '=' of `attr enum e (a, b) = b;`, empty without
  std::unique_ptr<Expr> assigned;           // what follows the '=' (may be null)
  AttrDecl() : Decl(DeclKind::Attr) {}
};

struct ModelDecl : Decl {
  std::string path;      // unescaped
  TextRange pathRange;   // including the quotes
  ModelDecl() : Decl(DeclKind::Model) {}
};

struct IncludeDecl : Decl {  // name is empty
  std::string path;
  TextRange pathRange;
  IncludeDecl() : Decl(DeclKind::Include) {}
};

struct StartDecl : Decl {  // name = the rule named
  SymbolId rule = kNoSymbol;  // resolved by analysis
  StartDecl() : Decl(DeclKind::Start) {}
};

// 1.2: `int doors` in `Doors(model cabin, int doors) -> ...`.
struct Parameter {
  ParamType type = ParamType::Float;
  TextRange typeRange;
  std::string name;
  TextRange nameRange;
  TextRange range;  // type through name
};

struct RuleDecl : Decl {
  TextRange paramsRange;  // '(' through ')' of the parameter list, empty without one
  std::vector<Parameter> params;
  TextRange arrowRange;
  std::vector<Item> items;
  // Where a reanalysis keeps what resolving this body added (an index into its program's memo),
  // so that the next one finds it without a lookup. Meaningless outside that program.
  std::uint32_t factsSlot = ~std::uint32_t{0};
  RuleDecl() : Decl(DeclKind::Rule) {}
};

struct Comment {
  TextRange range;
  bool block = false;
};

struct File {
  FileId file = kNoFile;
  std::vector<std::unique_ptr<Decl>> decls;  // in source order
  std::vector<Comment> comments;             // in source order
};

template <class T>
const T* as(const Decl& decl);
template <> inline const AttrDecl* as(const Decl& d) { return d.kind == DeclKind::Attr ? static_cast<const AttrDecl*>(&d) : nullptr; }
template <> inline const ModelDecl* as(const Decl& d) { return d.kind == DeclKind::Model ? static_cast<const ModelDecl*>(&d) : nullptr; }
template <> inline const IncludeDecl* as(const Decl& d) { return d.kind == DeclKind::Include ? static_cast<const IncludeDecl*>(&d) : nullptr; }
template <> inline const StartDecl* as(const Decl& d) { return d.kind == DeclKind::Start ? static_cast<const StartDecl*>(&d) : nullptr; }
template <> inline const RuleDecl* as(const Decl& d) { return d.kind == DeclKind::Rule ? static_cast<const RuleDecl*>(&d) : nullptr; }

// Anchors every expression of `decl` to its nodeBase (see Expr), once: from then on moving the
// declaration by `delta` is `nodeBase += delta` for its expressions.
void anchorNodes(Decl& decl);

// A stable, human-readable dump of the tree with byte ranges, for golden tests and debugging:
// one node per line, indented, e.g. `rule Car [12,40) name=[12,15)`.
// Without ranges (`withRanges = false`) two trees compare equal when only layout differs.
std::string dump(const File& file, bool withRanges = true);

// Calls `fn(expr)` for `root` and every expression below it, parents first.
template <class Fn>
void forEachExpr(const Expr& root, Fn&& fn) {
  fn(root);
  for (const auto& child : root.operands)
    if (child) forEachExpr(*child, fn);
}

}  // namespace ast
}  // namespace mcl
