// Declarations: the symbol table, attribute ranges and defaults, models, start, naming convention.
#include <algorithm>
#include <cctype>

#include "analysis_internal.h"

namespace mcl::detail {

namespace {

// The first sub-expression that is not a compile-time constant, or null.
const ast::Expr* firstNonConstant(const ast::Expr& expr) {
  const ast::Expr* found = nullptr;
  walkExpr(expr, [&](const ast::Expr& e) {
    if (found) return;
    switch (e.kind) {
      case ast::ExprKind::Variable:
      case ast::ExprKind::Name:
      case ast::ExprKind::Anchor:
      case ast::ExprKind::ParentField: found = &e; break;
      case ast::ExprKind::Call:
        if (e.name == "rand") found = &e;
        break;
      default: break;
    }
  });
  return found;
}



// A float attribute the program does not declare (a built-in size, a shape key), with its range.
Symbol floatAttribute(std::string name, AttrOrigin origin, double min, double max, double defaultValue) {
  Symbol s;
  s.kind = SymbolKind::Attribute;
  s.name = std::move(name);
  s.origin = origin;
  s.type = ast::AttrType::Float;
  s.hasRange = true;
  s.min = min;
  s.max = max;
  s.defaultValue = defaultValue;
  return s;
}

}  // namespace

const char* kindNoun(SymbolKind kind) {
  static const char* const nouns[] = {"attribute", "model", "rule"};  // by SymbolKind
  return nouns[static_cast<std::size_t>(kind)];
}

SymbolId Analyzer::addSymbol(Symbol symbol) {
  const SymbolId id = static_cast<SymbolId>(program_.symbols.size());
  program_.symbolsByName[static_cast<int>(symbol.kind)].emplace(symbol.name, id);
  program_.symbols.push_back(std::move(symbol));
  return id;
}

void Analyzer::declareBuiltins() {
  const std::pair<const char*, double> sizes[] = {{"width", 1.8}, {"height", 1.5}, {"length", 4.2}};
  for (const auto& [name, defaultValue] : sizes) {
    // The spec gives only defaults; a vehicle between 10 cm and 100 m keeps sizes positive, which
    // the interval checks rely on (docs/language.md).
    addSymbol(floatAttribute(name, AttrOrigin::BuiltIn, 0.1, 100, defaultValue));
  }
  // How worn the vehicle looks, 0 = new (docs/language.md, "wear"); a file may redeclare it.
  addSymbol(floatAttribute("wear", AttrOrigin::BuiltIn, 0, 1, 0));
}

bool Analyzer::reportDuplicate(SymbolKind kind, const std::string& name, FileId file, TextRange range) {
  const SymbolId existing = program_.lookup(kind, name);
  if (existing == kNoSymbol) return false;
  const Symbol& first = program_.symbols[existing];
  if (first.kind == SymbolKind::Attribute && first.origin == AttrOrigin::BuiltIn) return false;
  auto& d = report(codes::DuplicateDefinition, file, range,
                   std::string(kindNoun(kind)) + " '" + name + "' is defined twice");
  if (first.definition.file != kNoFile) note(d, first.definition.file, first.definition.range, "first defined here");
  return true;
}

void Analyzer::declareAll() {
  std::size_t declarations = 0;
  for (const auto& tree : program_.trees) declarations += tree.decls.size();
  // With room for rules that come: a patch adds their symbols at the end (moving 20 000 symbols,
  // or rehashing their names, costs milliseconds).
  const std::size_t room = declarations / 8 + 16;
  program_.symbols.reserve(program_.symbols.size() + declarations + room);
  program_.symbolsByName[static_cast<int>(SymbolKind::Rule)].reserve(declarations + room);
  ruleSymbols_.reserve(declarations);
  for (FileId file = 0; file < program_.trees.size(); ++file) {
    for (auto& decl : program_.trees[file].decls) {
      switch (decl->kind) {
        case ast::DeclKind::Attr: declareAttribute(file, static_cast<ast::AttrDecl&>(*decl)); break;
        case ast::DeclKind::Model: declareModel(file, static_cast<ast::ModelDecl&>(*decl)); break;
        case ast::DeclKind::Rule: declareRule(file, static_cast<ast::RuleDecl&>(*decl)); break;
        case ast::DeclKind::Include:
        case ast::DeclKind::Start: break;  // loading and resolveStart()
      }
    }
  }
}

void Analyzer::declareAttribute(FileId file, ast::AttrDecl& decl) {
  if (decl.name.empty()) return;  // the parser already reported the missing name
  if (reportDuplicate(SymbolKind::Attribute, decl.name, file, decl.nameRange)) {
    Symbol scratch;  // still check its arguments, so that every error shows at once
    validateAttribute(file, decl, scratch);
    return;
  }
  SymbolId id = program_.lookup(SymbolKind::Attribute, decl.name);
  if (id == kNoSymbol) {  // else a built-in size, redeclared to change its range or default
    Symbol s;
    s.kind = SymbolKind::Attribute;
    s.name = decl.name;
    id = addSymbol(std::move(s));
  }
  Symbol& symbol = program_.symbols[id];
  symbol.origin = AttrOrigin::Declared;
  symbol.definition = {file, decl.nameRange};
  symbol.decl = &decl;
  const std::size_t findings = program_.diagnostics.size();
  validateAttribute(file, decl, symbol);
  // A declaration that is an error, or lost text to a syntax error, leaves the range unknown, not
  // unbounded: no interval check concludes from it (analysis_internal.h).
  if (symbol.type != ast::AttrType::Bool &&
      (program_.diagnostics.size() != findings || facts_.overlapsSyntaxError(file, decl.range))) {
    if (unknownRange_.size() <= id) unknownRange_.resize(id + 1);
    unknownRange_[id] = true;
  }
}

void Analyzer::validateAttribute(FileId file, const ast::AttrDecl& decl, Symbol& s) {
  if (decl.type == ast::AttrType::Enum) return validateEnum(file, decl, s);
  if (decl.assigned)
    report(codes::InvalidAttributeDeclaration, file, decl.assignRange,
           "'=' gives the default of an enum attribute; the default of " + std::string(ast::attrTypeName(decl.type)) +
               " attribute '" + decl.name + "' is " +
               (decl.type == ast::AttrType::Bool ? "written (true) or (false)" : "the third number of its range (min, max, default)"));
  const bool size = isBuiltinSize(decl.name);
  s.type = decl.type;
  // A redeclared built-in (a size, `wear`) keeps its range and default unless the declaration
  // gives new ones; `wear` may be any type, since 1.1 files may declare it for their own use.
  if (!size && !(decl.name == "wear" && decl.type != ast::AttrType::Bool)) {
    s.hasRange = false;
    s.min = s.max = s.defaultValue = 0;
  }
  if (size && decl.type == ast::AttrType::Bool) {
    report(codes::InvalidAttributeDeclaration, file, decl.typeRange,
           "'" + decl.name + "' is the vehicle's size in metres; it cannot be a bool");
    s.type = ast::AttrType::Float;
    return;
  }
  const auto& args = decl.args;
  if (decl.argsRange.size() > 0 && args.empty()) {
    report(codes::InvalidAttributeDeclaration, file, decl.argsRange,
           "empty argument list for attribute '" + decl.name +
               "': write (min, max) or (min, max, default), or leave the parentheses off");
    return;
  }
  for (const auto& arg : args)
    if (!arg || hasErrorNode(*arg)) return;  // the syntax error says enough

  bool constant = true;
  for (const auto& arg : args) {
    if (const ast::Expr* bad = firstNonConstant(*arg)) {
      report(codes::InvalidAttributeDeclaration, file, bad->range(),
             "the range and default of attribute '" + decl.name + "' must be constants; '" +
                 textOf(file, bad->range()) + "' is not");
      constant = false;
    }
  }
  if (!constant) return;
  Scope scope;
  scope.file = file;
  std::vector<Value> values;
  for (const auto& arg : args) values.push_back(check(*arg, scope));

  if (decl.type == ast::AttrType::Bool) {
    if (args.size() > 1) {
      report(codes::InvalidAttributeDeclaration, file, decl.argsRange,
             "bool attribute '" + decl.name + "' cannot have a range; write (true) or (false) for a default");
    } else if (args.size() == 1) {
      if (values[0].type == Type::Bool) {
        s.defaultValue = values[0].canBeTrue && !values[0].canBeFalse ? 1 : 0;
      } else if (values[0].type == Type::Number) {
        report(codes::InvalidAttributeDeclaration, file, args[0]->range(),
               "the default of bool attribute '" + decl.name + "' must be true or false");
      }
    }
    return;
  }

  if (args.size() == 1 || args.size() > 3) {
    report(codes::InvalidAttributeDeclaration, file, decl.argsRange,
           "attribute '" + decl.name + "' takes (min, max) or (min, max, default), not " +
               std::to_string(args.size()) + (args.size() == 1 ? " argument" : " arguments"));
    return;
  }
  if (args.empty()) return;
  bool numeric = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (values[i].type == Type::Bool) {
      report(codes::InvalidAttributeDeclaration, file, args[i]->range(),
             std::string(i == 2 ? "the default" : i == 0 ? "the minimum" : "the maximum") + " of " +
                 ast::attrTypeName(decl.type) + " attribute '" + decl.name + "' must be a number");
      numeric = false;
    } else if (values[i].type != Type::Number) {
      numeric = false;
    } else if (decl.type == ast::AttrType::Int && !values[i].number.whole) {
      report(codes::InvalidAttributeDeclaration, file, args[i]->range(),
             "int attribute '" + decl.name + "' needs whole numbers; " + formatNumber(values[i].number.lo) +
                 " is not");
      numeric = false;
    }
  }
  if (!numeric) return;
  const double min = values[0].number.lo, max = values[1].number.lo;
  if (min > max) {
    report(codes::InvalidAttributeDeclaration, file, decl.argsRange,
           "the minimum of attribute '" + decl.name + "' (" + formatNumber(min) + ") is greater than its maximum (" +
               formatNumber(max) + ")");
    return;
  }
  const double defaultValue = args.size() == 3 ? values[2].number.lo : min;
  if (defaultValue < min || defaultValue > max) {
    report(codes::InvalidAttributeDeclaration, file, args[2]->range(),
           "the default of attribute '" + decl.name + "' (" + formatNumber(defaultValue) + ") is outside its range [" +
               formatNumber(min) + ", " + formatNumber(max) + "]");
    return;
  }
  s.hasRange = true;
  s.min = min;
  s.max = max;
  s.defaultValue = defaultValue;
}

void Analyzer::declareModel(FileId file, ast::ModelDecl& decl) {
  if (decl.name.empty()) return;
  if (reportDuplicate(SymbolKind::Model, decl.name, file, decl.nameRange)) return;
  Symbol s;
  s.kind = SymbolKind::Model;
  s.name = decl.name;
  s.definition = {file, decl.nameRange};
  s.decl = &decl;
  if (!decl.path.empty()) {
    s.resolvedPath = resolveRelative(program_.file(file).path, decl.path);
    const std::string base = s.resolvedPath.substr(s.resolvedPath.rfind('/') + 1);
    if (base.find('.') == std::string::npos)
      s.resolvedPath = options_.models ? options_.models->locate(s.resolvedPath) : s.resolvedPath + ".dae";
    // A refused part is never described nor loaded: nothing reads an empty path.
    if (refusePath(file, decl.pathRange, "model", decl.path, s.resolvedPath)) s.resolvedPath.clear();
  }
  addSymbol(std::move(s));
}

void Analyzer::declareRule(FileId file, ast::RuleDecl& decl) {
  if (decl.name.empty() || reportDuplicate(SymbolKind::Rule, decl.name, file, decl.nameRange)) {
    ruleSymbols_.push_back(kNoSymbol);
    return;
  }
  Symbol s;
  s.kind = SymbolKind::Rule;
  s.name = decl.name;
  s.definition = {file, decl.nameRange};
  s.decl = &decl;
  ruleSymbols_.push_back(addSymbol(std::move(s)));
}

void Analyzer::declareShapeKeyAttributes() {
  const std::size_t modelCount = program_.symbols.size();
  std::size_t keys = 0;
  for (const Symbol& s : program_.symbols)
    if (s.kind == SymbolKind::Model && s.info) keys += s.info->shapeKeys.size();
  if (program_.symbols.capacity() < modelCount + keys)  // one move of the table at most, with room as above
    program_.symbols.reserve(modelCount + keys + modelCount / 8 + 16);
  for (SymbolId id = 0; id < modelCount; ++id) {
    // Hold the part metadata itself: addSymbol() below may move the symbol table.
    const std::shared_ptr<const ModelInfo> info =
        program_.symbols[id].kind == SymbolKind::Model ? program_.symbols[id].info : nullptr;
    if (!info || info->status != ModelInfo::Status::Ok) continue;
    for (const auto& key : info->shapeKeys) {
      facts_.knownShapeKeys.insert(key);
      if (program_.lookup(SymbolKind::Attribute, key) != kNoSymbol) continue;  // a declared attr wins
      addSymbol(floatAttribute(key, AttrOrigin::ShapeKey, 0, 1, 0));
    }
  }
}

void Analyzer::resolveStart() {
  const ast::StartDecl* first = nullptr;
  FileId firstFile = kNoFile;
  for (FileId file = 0; file < program_.trees.size(); ++file) {
    for (auto& decl : program_.trees[file].decls) {
      if (decl->kind != ast::DeclKind::Start || decl->name.empty()) continue;
      auto& start = static_cast<ast::StartDecl&>(*decl);
      const SymbolId rule = program_.lookup(SymbolKind::Rule, start.name);
      if (rule != kNoSymbol) {
        start.rule = rule;
        addUse(rule, file, start.nameRange);
      }
      if (first) {
        auto& d = report(codes::StartProblem, file, start.nameRange,
                         "more than one start declaration: the program already starts with '" + first->name + "'");
        note(d, firstFile, first->nameRange, "first start declaration");
        continue;
      }
      first = &start;
      firstFile = file;
      if (rule == kNoSymbol) {
        auto& d = report(codes::StartProblem, file, start.nameRange,
                         "start names unknown rule '" + start.name + "'");
        suggest(d, start.name, namesOfKind(SymbolKind::Rule), file, start.nameRange);
      }
    }
  }
  if (first) {
    program_.startDecl = first;
    program_.start = first->rule;
    facts_.startIsValid = first->rule != kNoSymbol;
    // 1.2: generation calls the start rule with no arguments.
    const auto* startRule = facts_.startIsValid ? ast::as<ast::RuleDecl>(*program_.symbols[first->rule].decl) : nullptr;
    if (startRule && !startRule->params.empty()) {
      auto& d = report(codes::StartProblem, firstFile, first->nameRange,
                       "start rule '" + first->name + "' declares parameters, but generation begins with no arguments");
      note(d, program_.symbols[first->rule].definition.file, startRule->paramsRange, "its parameters");
    }
    return;
  }
  // No start: point at the first rule, the likeliest start, and offer to declare it.
  for (FileId file = 0; file < program_.trees.size(); ++file) {
    for (auto& decl : program_.trees[file].decls) {
      if (decl->kind != ast::DeclKind::Rule || decl->name.empty()) continue;
      auto& d = report(codes::StartProblem, file, decl->nameRange,
                       "the program has no start declaration; add `start " + decl->name + ";` to begin with this rule");
      d.fixes.push_back({"add `start " + decl->name + ";`", Applicability::Unsafe,
                         {{{file, {decl->range.begin, decl->range.begin}}, "start " + decl->name + ";\n\n"}}});
      return;
    }
  }
  const auto end = static_cast<std::uint32_t>(program_.file(0).text.size());
  report(codes::StartProblem, 0, {end, end}, "the program has no start declaration and no rules");
}


}  // namespace mcl::detail
