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
  Anchor,       // Model.anchor        name = model, member = anchor
  ParentField,  // parent.width        member = field
  Unary,        // -x, not x           operands[0]
  Binary,       // a + b               operands[0], operands[1]
  Call,         // min(a, b)           name = function, operands = arguments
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
enum class VariableRole : std::uint8_t { Unresolved, Attribute, Index, Count, ShapeKeyName };

struct Expr {
  ExprKind kind = ExprKind::Error;
  TextRange range;
  double number = 0;     // Number
  bool boolean = false;  // Bool
  std::string name;      // Variable, Name, Anchor (model), Call (function)
  TextRange nameRange;
  std::string member;    // Anchor (anchor name), ParentField (width|height|length)
  TextRange memberRange;
  UnaryOp unaryOp = UnaryOp::Negate;
  BinaryOp binaryOp = BinaryOp::Add;
  TextRange opRange;     // the operator token of Unary and Binary
  std::vector<std::unique_ptr<Expr>> operands;

  // Resolved by analysis.
  VariableRole role = VariableRole::Unresolved;
  SymbolId symbol = kNoSymbol;               // attribute (Variable), rule or model (Name, Anchor)
  const MathFunction* function = nullptr;    // Call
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
enum class AttrType : std::uint8_t { Int, Float, Bool };
const char* attrTypeName(AttrType type);

struct Decl {
  DeclKind kind;
  TextRange range;  // first token through ';' (or as far as the parser got)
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
  std::vector<std::unique_ptr<Expr>> args;  // min, max[, default] or the bool default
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

struct RuleDecl : Decl {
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
