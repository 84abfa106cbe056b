// Semantic tokens: what each name of a document is, from the last analysis.
#include <algorithm>

#include "mcl/lang/builtins.h"
#include "mcl/lsp/workspace.h"
#include "workspace_internal.h"

namespace mcl::lsp {

std::vector<SemanticToken> Workspace::semanticTokens(const std::string& path) {
  auto located = locate(path, {});
  if (!located) return {};
  const Program& prog = located->program;
  const FileId fid = located->file;
  struct Raw {
    TextRange range;
    TokenType type;
    std::uint32_t modifiers;
  };
  std::vector<Raw> raw;
  auto add = [&](TextRange range, TokenType type, std::uint32_t modifiers = 0) {
    if (range.size() > 0) raw.push_back({range, type, modifiers});
  };
  // `attr enum style (a, b) = b;`: `enum` is a keyword only here, the values are enum members.
  auto addAttribute = [&](const ast::AttrDecl& attr) {
    if (attr.type != ast::AttrType::Enum) return add(attr.nameRange, TokenType::Attribute, kDeclaration);
    add(attr.typeRange, TokenType::Keyword);
    add(attr.nameRange, TokenType::EnumAttribute, kDeclaration);
    for (const auto& value : attr.args)
      if (value && value->kind == ast::ExprKind::Variable) add(value->range(), TokenType::EnumValue, kDeclaration);
    if (attr.assigned && attr.assigned->kind == ast::ExprKind::Variable) add(attr.assigned->range(), TokenType::EnumValue);
  };
  const ast::File& tree = prog.trees[fid];
  for (const auto& decl : tree.decls) {
    switch (decl->kind) {
      case ast::DeclKind::Attr: addAttribute(static_cast<const ast::AttrDecl&>(*decl)); break;
      case ast::DeclKind::Model: add(decl->nameRange, TokenType::Model, kDeclaration); break;
      case ast::DeclKind::Rule:
        add(decl->nameRange, TokenType::Rule, kDeclaration);
        for (const auto& p : static_cast<const ast::RuleDecl&>(*decl).params)
          add(p.nameRange, TokenType::Parameter, kDeclaration);
        break;
      case ast::DeclKind::Start: add(decl->nameRange, TokenType::Rule); break;
      case ast::DeclKind::Include: break;
    }
  }
  walk::forEachCall(tree, [&](const ast::Call& call, const ast::RuleDecl&) {
    // `rotate` is no reserved word (docs/language.md): where it is the callee it is a keyword.
    if (call.callee == "rotate") add(call.calleeRange, TokenType::Keyword);
    else add(call.calleeRange, TokenType::Builtin, kDefaultLibrary);
  });
  walk::forEachExpr(tree, [&](const ast::Expr& e) {
    switch (e.kind) {
      case ast::ExprKind::Number: add(e.range(), TokenType::Number); break;
      case ast::ExprKind::Variable: {
        const Symbol* s = prog.symbol(e.symbol);
        if (e.role == ast::VariableRole::Parameter)
          add(e.range(), TokenType::Parameter);
        else if (e.role == ast::VariableRole::EnumValue)
          add(e.range(), TokenType::EnumValue);
        else if (s && s->type == ast::AttrType::Enum)
          add(e.range(), TokenType::EnumAttribute);
        else if (e.role == ast::VariableRole::Index || e.role == ast::VariableRole::Count)
          add(e.range(), TokenType::Variable, kDefaultLibrary);
        else if (e.role == ast::VariableRole::ShapeKeyName || (s && s->origin == AttrOrigin::ShapeKey))
          add(e.range(), TokenType::ShapeKey);
        else if (s)
          add(e.range(), TokenType::Attribute, s->origin == AttrOrigin::BuiltIn ? std::uint32_t{kDefaultLibrary} : 0u);
        break;
      }
      case ast::ExprKind::Name: {
        const Symbol* s = prog.symbol(e.symbol);
        if (s && s->kind == SymbolKind::Rule) add(e.range(), TokenType::Rule);
        else if (s && s->kind == SymbolKind::Model) add(e.range(), TokenType::Model);
        else if (findAlignment(e.name)) add(e.range(), TokenType::Alignment, kDefaultLibrary);
        break;
      }
      case ast::ExprKind::Anchor:
        add(e.nameRange(), e.parameter != ast::kNoIndex ? TokenType::Parameter : TokenType::Model);
        add(e.memberRange(), TokenType::Anchor);
        break;
      case ast::ExprKind::ParentField: add(e.memberRange(), TokenType::Field, kDefaultLibrary); break;
      case ast::ExprKind::Call:
        if (e.function) add(e.nameRange(), TokenType::Function, kDefaultLibrary);
        else if (const Symbol* s = prog.symbol(e.symbol); s && s->kind == SymbolKind::Rule) add(e.nameRange(), TokenType::Rule);
        break;
      default: break;
    }
  });
  std::sort(raw.begin(), raw.end(), [](const Raw& a, const Raw& b) { return a.range.begin < b.range.begin; });
  std::vector<SemanticToken> out;
  std::uint32_t lastEnd = 0;
  const LineIndex& lines = prog.file(fid).lines;
  for (const auto& r : raw) {
    if (!out.empty() && r.range.begin < lastEnd) continue;  // overlapping tokens are not allowed
    LineColumn start = lines.toLineColumn(r.range.begin, unit_);
    LineColumn end = lines.toLineColumn(r.range.end, unit_);
    if (end.line != start.line) continue;  // names never span lines; a broken range is dropped
    out.push_back({start.line, start.column, end.column - start.column, r.type, r.modifiers});
    lastEnd = r.range.end;
  }
  return out;
}

}  // namespace mcl::lsp
