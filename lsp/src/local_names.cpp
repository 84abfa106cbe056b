#include "local_names.h"

#include <algorithm>
#include <functional>

#include "mcl/lang/builtins.h"
#include "mcl/lang/tokens.h"
#include "workspace_internal.h"

namespace mcl::lsp::local {
namespace {

TextRange nameOf(const ast::Expr& e) { return e.nameRange().size() > 0 ? e.nameRange() : e.range(); }

bool namesParameter(const ast::Expr& e, std::uint32_t index) {
  if (e.parameter != index) return false;
  // A model parameter before '.' is an Anchor whose name is the parameter.
  return e.role == ast::VariableRole::Parameter || e.kind == ast::ExprKind::Anchor;
}

// The expression in the enum's declaration that lists value `value`.
const ast::Expr* valueDeclaration(const ast::AttrDecl& decl, const std::string& value) {
  for (const auto& arg : decl.args)
    if (arg && arg->kind == ast::ExprKind::Variable && arg->name == value) return arg.get();
  return nullptr;
}

const ast::AttrDecl* enumDeclOf(const Symbol* s) {
  if (!s || s->kind != SymbolKind::Attribute || s->type != ast::AttrType::Enum || !s->decl) return nullptr;
  return ast::as<ast::AttrDecl>(*s->decl);
}

std::optional<LocalName> parameterAt(FileId file, const ast::RuleDecl& rule, std::uint32_t offset) {
  LocalName found;
  found.kind = LocalName::Kind::Parameter;
  found.rule = &rule;
  found.ruleFile = file;
  for (std::uint32_t i = 0; i < rule.params.size(); ++i)
    if (rule.params[i].nameRange.size() > 0 && rule.params[i].nameRange.touches(offset)) {
      found.parameter = i;
      found.where = {file, rule.params[i].nameRange, true};
    }
  if (found.parameter == ast::kNoIndex)
    walk::forEachExprIn(rule, [&](const ast::Expr& e) {
      if (found.parameter != ast::kNoIndex || e.parameter >= rule.params.size()) return;
      if (namesParameter(e, e.parameter) && nameOf(e).touches(offset)) {
        found.parameter = e.parameter;
        found.where = {file, nameOf(e), false};
      }
    });
  if (found.parameter == ast::kNoIndex) return std::nullopt;
  found.name = rule.params[found.parameter].name;
  return found;
}

std::optional<LocalName> enumValueAt(const Program& program, FileId file, std::uint32_t offset) {
  std::optional<LocalName> found;
  auto take = [&](SymbolId attribute, const std::string& value, TextRange where, bool isDefinition) {
    const Symbol* s = program.symbol(attribute);
    if (!s) return;
    const auto at = std::find(s->enumValues.begin(), s->enumValues.end(), value);
    if (at == s->enumValues.end()) return;
    LocalName name;
    name.kind = LocalName::Kind::EnumValue;
    name.name = value;
    name.attribute = attribute;
    name.value = static_cast<std::uint32_t>(at - s->enumValues.begin());
    name.where = {file, where, isDefinition};
    found = std::move(name);
  };
  // Only a declaration whose range touches the cursor is searched: the few that may, not the file.
  for (const ast::Decl* decl : walk::declarationsAt(program.trees[file], offset)) {
    if (found) break;
    if (!decl->range.touches(offset)) continue;
    if (const auto* attr = ast::as<ast::AttrDecl>(*decl); attr && attr->type == ast::AttrType::Enum) {
      const SymbolId id = program.lookup(SymbolKind::Attribute, attr->name);
      const Symbol* s = program.symbol(id);
      if (!s || s->decl != attr) continue;
      for (const auto& arg : attr->args)
        if (arg && arg->kind == ast::ExprKind::Variable && nameOf(*arg).touches(offset))
          take(id, arg->name, nameOf(*arg), valueDeclaration(*attr, arg->name) == arg.get());
      if (!found && attr->assigned && attr->assigned->kind == ast::ExprKind::Variable &&
          nameOf(*attr->assigned).touches(offset))
        take(id, attr->assigned->name, nameOf(*attr->assigned), false);
    }
    if (const auto* rule = ast::as<ast::RuleDecl>(*decl))
      walk::forEachExprIn(*rule, [&](const ast::Expr& e) {
        if (!found && e.role == ast::VariableRole::EnumValue && nameOf(e).touches(offset))
          take(e.symbol, e.name, nameOf(e), false);
      });
  }
  return found;
}

}  // namespace

const ast::RuleDecl* ruleDeclOf(const Symbol* rule) {
  if (!rule || rule->kind != SymbolKind::Rule || !rule->decl) return nullptr;
  return ast::as<ast::RuleDecl>(*rule->decl);
}

std::string parameterList(const ast::RuleDecl& rule) {
  std::string text = "(";
  for (std::size_t i = 0; i < rule.params.size(); ++i)
    text += (i ? ", " : "") + std::string(ast::paramTypeName(rule.params[i].type)) + " " + rule.params[i].name;
  return text + ")";
}

std::optional<LocalName> localNameAt(const Program& program, FileId file, std::uint32_t offset) {
  if (file >= program.trees.size()) return std::nullopt;
  // The declarations that may hold `offset`, found by bisection: a walk from the file's start
  // would read every declaration before it.
  for (const ast::Decl* decl : walk::declarationsAt(program.trees[file], offset))
    if (const auto* rule = ast::as<ast::RuleDecl>(*decl); rule && !rule->params.empty() && rule->range.touches(offset))
      if (auto found = parameterAt(file, *rule, offset)) return found;
  return enumValueAt(program, file, offset);
}

std::vector<Occurrence> occurrencesOf(const Program& program, const LocalName& name) {
  std::vector<Occurrence> out;
  if (name.kind == LocalName::Kind::Parameter) {
    if (!name.rule || name.parameter >= name.rule->params.size()) return out;
    out.push_back({name.ruleFile, name.rule->params[name.parameter].nameRange, true});
    walk::forEachExprIn(*name.rule, [&](const ast::Expr& e) {
      if (namesParameter(e, name.parameter)) out.push_back({name.ruleFile, nameOf(e), false});
    });
  } else {
    const Symbol* s = program.symbol(name.attribute);
    const ast::AttrDecl* decl = enumDeclOf(s);
    if (!decl) return out;
    if (const ast::Expr* declared = valueDeclaration(*decl, name.name))
      out.push_back({s->definition.file, nameOf(*declared), true});
    if (decl->assigned && decl->assigned->kind == ast::ExprKind::Variable && decl->assigned->name == name.name)
      out.push_back({s->definition.file, nameOf(*decl->assigned), false});
    for (FileId file = 0; file < program.trees.size(); ++file)
      for (const auto& d : program.trees[file].decls)
        if (const auto* rule = ast::as<ast::RuleDecl>(*d))
          walk::forEachExprIn(*rule, [&](const ast::Expr& e) {
            if (e.role == ast::VariableRole::EnumValue && e.symbol == name.attribute && e.enumValue == name.value)
              out.push_back({file, nameOf(e), false});
          });
  }
  std::stable_sort(out.begin() + (out.empty() ? 0 : 1), out.end(), [](const Occurrence& a, const Occurrence& b) {
    return a.file != b.file ? a.file < b.file : a.range.begin < b.range.begin;
  });
  return out;
}

std::string parameterDoc(const Program& program, const LocalName& parameter) {
  if (parameter.kind != LocalName::Kind::Parameter || !parameter.rule) return {};
  const auto& params = parameter.rule->params;
  if (parameter.parameter >= params.size()) return {};
  const std::uint32_t from = parameter.parameter == 0 ? parameter.rule->paramsRange.begin
                                                      : params[parameter.parameter - 1].range.end;
  const std::uint32_t to = params[parameter.parameter].range.begin;
  const std::string& text = program.file(parameter.ruleFile).text;
  std::string doc;
  for (const auto& c : program.trees[parameter.ruleFile].comments) {
    if (c.range.begin < from || c.range.end > to) continue;
    std::string body = text.substr(c.range.begin + 2, c.range.size() - 2);
    if (c.block && body.size() >= 2) body.resize(body.size() - 2);
    const auto first = body.find_first_not_of(" \t*");
    const auto last = body.find_last_not_of(" \t\r\n*");
    if (first == std::string::npos || last < first) continue;
    if (!doc.empty()) doc += "\n";
    doc += body.substr(first, last - first + 1);
  }
  return doc;
}

std::string enumValueList(const Symbol& attribute) {
  std::string text;
  for (std::size_t i = 0; i < attribute.enumValues.size(); ++i) text += (i ? " | " : "") + attribute.enumValues[i];
  return text;
}

std::string hoverText(const Program& program, const LocalName& name) {
  if (name.kind == LocalName::Kind::Parameter) {
    const ast::Parameter& p = name.rule->params[name.parameter];
    std::string text = "**parameter** `" + std::string(ast::paramTypeName(p.type)) + " " + p.name + "` of rule `" +
                       name.rule->name + parameterList(*name.rule) + "`";
    text += p.type == ast::ParamType::Model ? "\n\nA model the caller passes: `render(" + p.name + ")`, `" + p.name +
                                                  ".anchor` in `snap_container`, or an argument for a model parameter."
                                            : "\n\nThe value the caller passes, evaluated at the call.";
    const std::string doc = parameterDoc(program, name);
    if (!doc.empty()) text += "\n\n" + doc;
    return text;
  }
  const Symbol* s = program.symbol(name.attribute);
  std::string text = "**enum value** `" + name.name + "` of `" + (s ? s->name : std::string()) + "`";
  if (s) {
    text += " (`" + enumValueList(*s) + "`)";
    if (name.value == static_cast<std::uint32_t>(s->defaultValue)) text += "\n\nthe default";
  }
  return text;
}

std::string renameRefusal(const Program& program, const LocalName& name, const std::string& newName) {
  const bool reserved = newName == "index" || newName == "count" || findMathFunction(newName) || isBuiltinCallee(newName);
  if (!isSingleToken(newName, TokenKind::Variable) || reserved)
    return "'" + newName + "' is not a valid " +
           std::string(name.kind == LocalName::Kind::Parameter ? "parameter" : "enum value") +
           " name (lower case, not a keyword, built-in, index or count)";
  if (newName == name.name) return {};
  if (name.kind == LocalName::Kind::Parameter) {
    for (const auto& p : name.rule->params)
      if (p.name == newName) return "rule '" + name.rule->name + "' already has a parameter '" + newName + "'";
    // The parameter would hide the attribute in this rule, and uses of it there would change meaning.
    if (program.lookup(SymbolKind::Attribute, newName) != kNoSymbol)
      return "'" + newName + "' is an attribute; a parameter of that name would hide it in rule '" + name.rule->name + "'";
    return {};
  }
  const Symbol* s = program.symbol(name.attribute);
  if (s && std::find(s->enumValues.begin(), s->enumValues.end(), newName) != s->enumValues.end())
    return "enum attribute '" + s->name + "' already has a value '" + newName + "'";
  return {};
}

}  // namespace mcl::lsp::local
