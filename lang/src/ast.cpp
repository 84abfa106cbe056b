#include "mcl/lang/ast.h"

namespace mcl::ast {

const char* opSpelling(BinaryOp op) {
  switch (op) {
    case BinaryOp::Or: return "or";
    case BinaryOp::And: return "and";
    case BinaryOp::Less: return "<";
    case BinaryOp::LessEqual: return "<=";
    case BinaryOp::Greater: return ">";
    case BinaryOp::GreaterEqual: return ">=";
    case BinaryOp::Equal: return "==";
    case BinaryOp::NotEqual: return "!=";
    case BinaryOp::Add: return "+";
    case BinaryOp::Subtract: return "-";
    case BinaryOp::Multiply: return "*";
    case BinaryOp::Divide: return "/";
    case BinaryOp::Modulo: return "%";
  }
  return "?";
}

const char* opSpelling(UnaryOp op) { return op == UnaryOp::Negate ? "-" : "not"; }

const char* attrTypeName(AttrType type) {
  static const char* const names[] = {"int", "float", "bool", "enum"};  // by AttrType
  return names[static_cast<std::size_t>(type)];
}

const char* paramTypeName(ParamType type) {
  static const char* const names[] = {"int", "float", "bool", "model"};  // by ParamType
  return names[static_cast<std::size_t>(type)];
}

namespace {
// Recursive to a bounded depth; deeper operands wait in `deeper` (a chain `a + b + c …` nests as
// deep as it is long), which stays unallocated for ordinary expressions.
constexpr unsigned kAnchorRecursion = 32;
void anchorTree(Expr& e, const std::uint32_t* base, unsigned depth, std::vector<Expr*>& deeper) {
  e.anchorTo(base);
  for (auto& child : e.operands) {
    if (!child) continue;
    if (depth < kAnchorRecursion) anchorTree(*child, base, depth + 1, deeper);
    else deeper.push_back(child.get());
  }
}
void anchorTree(Expr& root, const std::uint32_t* base) {
  std::vector<Expr*> deeper;
  anchorTree(root, base, 0, deeper);
  while (!deeper.empty()) {
    Expr* e = deeper.back();
    deeper.pop_back();
    anchorTree(*e, base, 0, deeper);
  }
}
}  // namespace

void anchorNodes(Decl& decl) {
  if (decl.nodesAnchored) return;
  decl.nodesAnchored = true;
  const std::uint32_t* base = &decl.nodeBase;
  auto anchor = [&](std::unique_ptr<Expr>& e) {
    if (e) anchorTree(*e, base);
  };
  if (decl.kind == DeclKind::Attr) {
    auto& attr = static_cast<AttrDecl&>(decl);
    for (auto& arg : attr.args) anchor(arg);
    anchor(attr.assigned);
  } else if (decl.kind == DeclKind::Rule) {
    for (auto& item : static_cast<RuleDecl&>(decl).items) {
      anchor(item.condition);
      for (Branch* branch : {&item.then, item.otherwise ? &*item.otherwise : nullptr}) {
        if (!branch) continue;
        for (auto& arg : branch->call.args) anchor(arg);
        anchor(branch->quantity);
      }
    }
  }
}

}  // namespace mcl::ast

#include <sstream>

namespace mcl::ast {
namespace {

thread_local bool gWithRanges = true;
void put(std::ostringstream& out, TextRange r) {
  if (gWithRanges) out << '[' << r.begin << ',' << r.end << ')';
}

void dumpExpr(std::ostringstream& out, const Expr& e, int depth) {
  out << std::string(static_cast<std::size_t>(depth) * 2, ' ');
  switch (e.kind) {
    case ExprKind::Number: out << "number " << e.number; break;
    case ExprKind::Bool: out << "bool " << (e.boolean ? "true" : "false"); break;
    case ExprKind::Variable: out << "variable " << e.name; break;
    case ExprKind::Name: out << "name " << e.name; break;
    case ExprKind::Anchor: out << "anchor " << e.name << '.' << e.member; break;
    case ExprKind::ParentField: out << "parent." << e.member; break;
    case ExprKind::Unary: out << "unary " << opSpelling(e.unaryOp); break;
    case ExprKind::Binary: out << "binary " << opSpelling(e.binaryOp); break;
    case ExprKind::Call: out << "call " << e.name; break;
    case ExprKind::Error: out << "error"; break;
  }
  out << ' ';
  put(out, e.range());
  out << '\n';
  for (const auto& child : e.operands)
    if (child) dumpExpr(out, *child, depth + 1);
}

void dumpBranch(std::ostringstream& out, const char* label, const Branch& b, int depth) {
  std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  out << indent << label << ' ' << b.call.callee << ' ';
  put(out, b.call.range);
  out << " callee=";
  put(out, b.call.calleeRange);
  out << '\n';
  for (const auto& a : b.call.args) dumpExpr(out, *a, depth + 1);
  if (b.quantity) {
    out << indent << "  times\n";
    dumpExpr(out, *b.quantity, depth + 2);
  }
}

}  // namespace

std::string dump(const File& file, bool withRanges) {
  gWithRanges = withRanges;
  std::ostringstream out;
  for (const auto& decl : file.decls) {
    const char* kind = "";
    switch (decl->kind) {
      case DeclKind::Attr: kind = "attr"; break;
      case DeclKind::Model: kind = "model"; break;
      case DeclKind::Include: kind = "include"; break;
      case DeclKind::Start: kind = "start"; break;
      case DeclKind::Rule: kind = "rule"; break;
    }
    out << kind << ' ' << decl->name << ' ';
    put(out, decl->range);
    out << " name=";
    put(out, decl->nameRange);
    if (auto* a = as<AttrDecl>(*decl)) out << " type=" << attrTypeName(a->type);
    if (auto* m = as<ModelDecl>(*decl)) out << " path=\"" << m->path << '"';
    if (auto* i = as<IncludeDecl>(*decl)) out << " path=\"" << i->path << '"';
    if (!decl->doc.empty()) out << " doc=\"" << decl->doc << '"';
    out << '\n';
    if (auto* a = as<AttrDecl>(*decl)) {
      for (const auto& arg : a->args) dumpExpr(out, *arg, 1);
      if (a->assigned) {
        out << "  = ";
        put(out, a->assignRange);
        out << '\n';
        dumpExpr(out, *a->assigned, 2);
      }
    }
    if (auto* r = as<RuleDecl>(*decl)) {
      if (r->paramsRange.size() > 0) {
        out << "  params ";
        put(out, r->paramsRange);
        out << '\n';
      }
      for (const auto& p : r->params) {
        out << "    param " << paramTypeName(p.type) << ' ' << p.name << ' ';
        put(out, p.range);
        out << " type=";
        put(out, p.typeRange);
        out << " name=";
        put(out, p.nameRange);
        out << '\n';
      }
      for (const auto& item : r->items) {
        out << "  item ";
        put(out, item.range);
        out << '\n';
        if (item.condition) {
          out << "    if\n";
          dumpExpr(out, *item.condition, 3);
        }
        dumpBranch(out, "then", item.then, 2);
        if (item.otherwise) dumpBranch(out, "else", *item.otherwise, 2);
      }
    }
  }
  for (const auto& c : file.comments) {
    out << (c.block ? "block-comment " : "line-comment ");
    put(out, c.range);
    out << '\n';
  }
  return out.str();
}

}  // namespace mcl::ast
