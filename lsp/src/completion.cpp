// Completion and signature help. Both read the text around the cursor (which is usually broken
// while the user types) and take names from the last analysis, so they never wait for a re-parse.
#include <algorithm>
#include <cctype>

#include "mcl/lang/builtins.h"
#include "mcl/lang/tokens.h"
#include "mcl/lsp/workspace.h"
#include "local_names.h"
#include "workspace_internal.h"

namespace mcl::lsp {
namespace {

struct Token {
  enum Kind { Word, Number, String, Punct } kind;
  std::uint32_t begin, end;
  std::string text;
};

// The tokens of the declaration the cursor is in: from the last top-level `;` before `cursor`
// up to `cursor`, by the language's lexer on the text before the cursor (so that a word being
// typed ends there). `insideCommentOrString` is set when the cursor is in a comment or a string.
std::vector<Token> tokensBefore(const std::string& text, std::uint32_t from, std::uint32_t cursor,
                                bool& insideCommentOrString) {
  std::vector<Token> tokens;
  insideCommentOrString = false;
  cursor = std::min<std::uint32_t>(cursor, static_cast<std::uint32_t>(text.size()));
  from = std::min(from, cursor);
  const std::string_view before = std::string_view(text).substr(from, cursor - from);
  for (const SourceToken& t : tokenize(before, from == 0)) {
    const std::uint32_t begin = from + t.begin, end = from + t.end;
    Token::Kind kind = Token::Punct;
    switch (t.kind) {
      case TokenKind::Comment:
        // A line comment runs to the end of its line: one that reaches the cursor holds it.
        if (end == cursor && text.compare(begin, 2, "//") == 0) insideCommentOrString = true;
        if (insideCommentOrString) return tokens;
        continue;
      case TokenKind::UnterminatedComment:
        insideCommentOrString = true;
        return tokens;
      case TokenKind::UnterminatedString:
        // Open at the cursor unless a line break ended it first.
        if (end == cursor || (text[end] != '\n' && text[end] != '\r')) {
          insideCommentOrString = true;
          return tokens;
        }
        kind = Token::String;
        break;
      case TokenKind::String: kind = Token::String; break;
      case TokenKind::Name:
      case TokenKind::Variable:
      case TokenKind::Keyword: kind = Token::Word; break;
      case TokenKind::Number: kind = Token::Number; break;
      case TokenKind::Punctuation:
      case TokenKind::Unknown:
        if (text[begin] == ';') {
          tokens.clear();  // a new declaration starts
          continue;
        }
        break;
    }
    tokens.push_back({kind, begin, end, text.substr(begin, end - begin)});
  }
  return tokens;
}

// What an argument already typed looks like, to narrow the overloads.
ValueKind guessKind(const std::vector<Token>& arg) {
  if (arg.size() == 1 && arg[0].kind == Token::Word && std::isupper(static_cast<unsigned char>(arg[0].text[0])))
    return findAlignment(arg[0].text) ? ValueKind::Alignment : ValueKind::Rule;
  if (arg.size() == 3 && arg[1].text == "." && arg[0].kind == Token::Word &&
      std::isupper(static_cast<unsigned char>(arg[0].text[0])))
    return ValueKind::Anchor;
  return ValueKind::Number;
}

bool compatible(ValueKind param, ValueKind typed) {
  if (param == typed) return true;
  // An upper-case name may be a rule or a model; a lower-case word a number or a shape key.
  if (typed == ValueKind::Rule && param == ValueKind::Model) return true;
  if (typed == ValueKind::Number && param == ValueKind::ShapeKey) return true;
  return false;
}

struct OpenCall {
  bool found = false;
  std::string callee;
  std::uint32_t argIndex = 0;
  std::vector<std::vector<Token>> previousArgs;
};

// The innermost call whose '(' is still open before the cursor.
OpenCall openCall(const std::vector<Token>& tokens, std::size_t end) {
  std::vector<std::size_t> stack;
  for (std::size_t i = 0; i < end; ++i) {
    if (tokens[i].text == "(") stack.push_back(i);
    if (tokens[i].text == ")" && !stack.empty()) stack.pop_back();
  }
  OpenCall call;
  if (stack.empty()) return call;
  std::size_t open = stack.back();
  if (open == 0 || tokens[open - 1].kind != Token::Word) return call;
  call.found = true;
  call.callee = tokens[open - 1].text;
  std::vector<Token> current;
  int depth = 0;
  for (std::size_t i = open + 1; i < end; ++i) {
    const std::string& t = tokens[i].text;
    if (t == "(") ++depth;
    if (t == ")") --depth;
    if (t == "," && depth == 0) {
      call.previousArgs.push_back(current);
      current.clear();
      ++call.argIndex;
      continue;
    }
    current.push_back(tokens[i]);
  }
  return call;
}

// `Doors(model cabin, int doors) ->`: the parameters of the rule being written, read from its
// head as typed (the last analysis may not have it yet). Empty without a parameter list.
struct TypedParameter {
  std::string type, name;
};
std::vector<TypedParameter> headParameters(const std::vector<Token>& tokens, std::size_t arrow) {
  std::vector<TypedParameter> out;
  if (arrow < 2 || tokens[1].text != "(") return out;
  for (std::size_t i = 2; i + 1 < arrow; i += 3) {
    if (tokens[i].kind != Token::Word || tokens[i + 1].kind != Token::Word) break;
    out.push_back({tokens[i].text, tokens[i + 1].text});
    if (i + 2 >= arrow || tokens[i + 2].text != ",") break;
  }
  return out;
}

std::vector<const BuiltinOverload*> viableOverloads(const OpenCall& call) {
  std::vector<const BuiltinOverload*> out;
  for (const auto* o : overloadsOf(call.callee)) {
    if (o->params.size() <= call.argIndex) continue;
    bool ok = true;
    for (std::size_t i = 0; i < call.previousArgs.size(); ++i)
      if (!compatible(o->params[i].kind, guessKind(call.previousArgs[i]))) ok = false;
    if (ok) out.push_back(o);
  }
  return out;
}

std::string snippetFor(const BuiltinOverload& o) {
  std::string text = std::string(o.callee) + "(";
  for (std::size_t i = 0; i < o.params.size(); ++i) {
    if (i) text += ", ";
    text += "${" + std::to_string(i + 1) + ":" + o.params[i].name + "}";
  }
  return text + ")";
}

std::string snippetFor(const Symbol& rule, const ast::RuleDecl& decl) {
  std::string text = rule.name + "(";
  for (std::size_t i = 0; i < decl.params.size(); ++i)
    text += (i ? ", " : "") + ("${" + std::to_string(i + 1) + ":" + decl.params[i].name + "}");
  return text + ")";
}

std::string snippetFor(const MathFunction& f) {
  std::string text = std::string(f.name) + "(";
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    if (i) text += ", ";
    text += "${" + std::to_string(i + 1) + ":" + f.params[i] + "}";
  }
  return text + ")";
}

// The candidates of each kind, from the last analysis (`prog` may be null).
struct Candidates {
  CompletionList& list;
  const Program* prog;
  std::vector<TypedParameter> parameters;  // of the rule whose body is being typed

  void add(std::string label, CompletionKind kind, std::string detail = {}, std::string documentation = {},
           std::string insert = {}, bool snippet = false) {
    list.items.push_back({std::move(label), kind, std::move(detail), std::move(documentation), std::move(insert), snippet});
  }
  template <class Fn>
  void symbolsOf(SymbolKind kind, Fn&& fn) {
    if (!prog) return;
    if (kind != SymbolKind::Rule) {
      for (const auto& s : prog->symbols)
        if (s.kind == kind) fn(s);
      return;
    }
    // Rules in declaration order: a patched analysis adds a new rule's symbol at the end of the
    // table, and which items are kept past the cap must not depend on that.
    std::vector<const Symbol*> rules;
    for (const auto& s : prog->symbols)
      if (s.kind == kind) rules.push_back(&s);
    auto declaredBefore = [](const Symbol* a, const Symbol* b) {
      return a->definition.file != b->definition.file ? a->definition.file < b->definition.file
                                                      : a->definition.range.begin < b->definition.range.begin;
    };
    if (!std::is_sorted(rules.begin(), rules.end(), declaredBefore)) std::sort(rules.begin(), rules.end(), declaredBefore);
    for (const Symbol* s : rules) fn(*s);
  }
  void rules() {
    symbolsOf(SymbolKind::Rule, [&](const Symbol& s) {
      const ast::RuleDecl* decl = local::ruleDeclOf(&s);
      if (decl && !decl->params.empty())  // a snippet with a place for each argument
        return add(s.name, CompletionKind::Rule, "rule " + s.name + local::parameterList(*decl), decl->doc,
                   snippetFor(s, *decl), true);
      add(s.name, CompletionKind::Rule, "rule", s.decl ? s.decl->doc : std::string());
    });
  }
  void models(bool withDot) {
    symbolsOf(SymbolKind::Model, [&](const Symbol& s) {
      add(s.name, CompletionKind::Model, "model " + (s.resolvedPath.empty() ? std::string() : s.resolvedPath),
          s.decl ? s.decl->doc : std::string(), withDot ? s.name + "." : std::string());
    });
    for (const auto& p : parameters)
      if (p.type == "model") add(p.name, CompletionKind::Parameter, "model parameter", {}, withDot ? p.name + "." : std::string());
  }
  void parameterTypes() {
    for (const char* type : {"int", "float", "bool", "model"}) add(type, CompletionKind::Type, "parameter type");
  }
  // After `style ==` or `style !=`: the values of that enum, and nothing else.
  bool enumValuesOf(const std::string& attribute) {
    if (!prog) return false;
    const Symbol* s = prog->symbol(prog->lookup(SymbolKind::Attribute, attribute));
    if (!s || s->type != ast::AttrType::Enum) return false;
    for (const auto& p : parameters)
      if (p.name == attribute) return false;  // the parameter hides the attribute
    for (const auto& value : s->enumValues) add(value, CompletionKind::EnumValue, "value of " + s->name);
    return true;
  }
  // After `coupe ==` or `coupe !=`, a value written first: the enum attributes it is a value of
  // (the comparison works both ways round, docs/language.md). False, offering nothing, when the
  // word is no value of any enum, or is an attribute or parameter itself (then it compares as one).
  bool enumsWithValue(const std::string& value) {
    if (!prog || prog->lookup(SymbolKind::Attribute, value) != kNoSymbol) return false;
    for (const auto& p : parameters)
      if (p.name == value) return false;
    bool any = false;
    symbolsOf(SymbolKind::Attribute, [&](const Symbol& s) {
      if (s.type != ast::AttrType::Enum ||
          std::find(s.enumValues.begin(), s.enumValues.end(), value) == s.enumValues.end())
        return;
      for (const auto& p : parameters)
        if (p.name == s.name) return;  // hidden by a parameter of the rule: not the attribute here
      std::string values;
      for (const auto& v : s.enumValues) values += (values.empty() ? "" : " | ") + v;
      add(s.name, CompletionKind::Attribute, "enum " + values, s.decl ? s.decl->doc : std::string());
      any = true;
    });
    return any;
  }
  // Inside `finish(`: the named finishes (a number starts the other overload).
  void finishes() {
    for (const auto& f : finishNames())
      add(f.name, CompletionKind::EnumValue, "finish: roughness " + trimmed(f.roughness) + ", metalness " +
                                                 trimmed(f.metalness) + ", clearcoat " + trimmed(f.clearcoat));
  }
  static std::string trimmed(double value) {
    std::string text = std::to_string(value);
    while (text.size() > 1 && text.back() == '0') text.pop_back();
    if (!text.empty() && text.back() == '.') text.pop_back();
    return text;
  }
  void alignments() {
    for (const auto& a : alignmentNames()) add(a.name, CompletionKind::Alignment, "alignment");
  }
  void shapeKeys() {
    std::set<std::string> keys;
    symbolsOf(SymbolKind::Attribute, [&](const Symbol& s) {
      if (s.origin == AttrOrigin::ShapeKey) keys.insert(s.name);
    });
    symbolsOf(SymbolKind::Model, [&](const Symbol& s) {
      if (s.info)
        for (const auto& k : s.info->shapeKeys) keys.insert(k);
    });
    for (const auto& k : keys) add(k, CompletionKind::ShapeKey, "shape key");
  }
  void expression() {
    for (const auto& p : parameters)
      if (p.type != "model") add(p.name, CompletionKind::Parameter, p.type + " parameter");
    symbolsOf(SymbolKind::Attribute, [&](const Symbol& s) {
      const char* what = s.origin == AttrOrigin::ShapeKey ? "shape key" : ast::attrTypeName(s.type);
      add(s.name, s.origin == AttrOrigin::ShapeKey ? CompletionKind::ShapeKey : CompletionKind::Attribute, what,
          s.decl ? s.decl->doc : std::string());
    });
    for (const auto& f : mathFunctions()) add(f.name, CompletionKind::Function, "function", f.summary, snippetFor(f), true);
    add("parent", CompletionKind::Keyword, "the parent container's size", {}, "parent.");
    add("index", CompletionKind::Keyword, "0 … count-1 inside a quantified call");
    add("count", CompletionKind::Keyword, "the quantity of a quantified call");
    for (const char* word : {"true", "false", "not", "and", "or"}) add(word, CompletionKind::Keyword);
  }
  void calls() {
    for (const auto& o : builtinOverloads()) add(o.label(), CompletionKind::Snippet, "built-in", o.summary, snippetFor(o), true);
  }
};

}  // namespace

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// Keeps the items that match the word typed so far (prefix first, then subsequence matches),
// at most kMaxCompletionItems of them, so that a file with thousands of rules stays fast.
void narrow(CompletionList& list, const std::string& typed) {
  std::string word(typed);
  for (char& c : word) c = lower(c);
  auto isPrefix = [&](const std::string& label) {
    if (label.size() < word.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i)
      if (lower(label[i]) != word[i]) return false;
    return true;
  };
  auto isSubsequence = [&](const std::string& label) {
    std::size_t at = 0;
    for (char c : label)
      if (at < word.size() && lower(c) == word[at]) ++at;
    return at == word.size();
  };
  // Prefix matches keep their order and move to the front; the subsequence matches follow.
  std::vector<CompletionView> fuzzy;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    CompletionView& item = list.items[i];
    if (isPrefix(item.label)) {
      if (kept != i) list.items[kept] = std::move(item);
      ++kept;
    } else if (kept + fuzzy.size() <= kMaxCompletionItems && isSubsequence(item.label)) {
      fuzzy.push_back(std::move(item));
    }
  }
  list.items.resize(kept);
  for (auto& item : fuzzy) list.items.push_back(std::move(item));
  if (list.items.size() > kMaxCompletionItems) {
    list.items.resize(kMaxCompletionItems);
    list.incomplete = true;
  }
}

}  // namespace

std::uint32_t Workspace::scanStart(const Document& doc, std::uint32_t cursor) const {
  // The start of the declaration before the cursor, from the last analysis: scanning from there
  // instead of from the top keeps completion fast in long files. The analysis may be an edit
  // old, so the declaration is used only if its name is still where it was.
  const Program* prog = doc.program.get();
  if (!prog) return 0;
  auto fid = prog->findFile(doc.path);
  if (!fid) return 0;
  const auto& decls = prog->trees[*fid].decls;
  auto after = std::upper_bound(decls.begin(), decls.end(), cursor,
                                [](std::uint32_t offset, const std::unique_ptr<ast::Decl>& d) { return offset < d->range.begin; });
  while (after != decls.begin()) {
    --after;
    const ast::Decl& d = **after;
    if (d.range.begin >= cursor) continue;
    bool unchanged = !d.name.empty() && d.nameRange.end <= doc.text.size() &&
                     doc.text.compare(d.nameRange.begin, d.nameRange.size(), d.name) == 0 &&
                     (d.range.begin == 0 || doc.text[d.range.begin - 1] == '\n');
    if (unchanged) return d.range.begin;
  }
  return 0;
}

CompletionList Workspace::complete(const std::string& path, LineColumn at) {
  CompletionList list = completeAll(path, at);
  Document* doc = find(path);
  if (doc && list.replace) {
    std::uint32_t begin = offsetOf(*doc, list.replace->start), end = offsetOf(*doc, at);
    narrow(list, doc->text.substr(begin, end - begin));
  }
  return list;
}

CompletionList Workspace::completeAll(const std::string& path, LineColumn at) {
  CompletionList list;
  Document* doc = find(path);
  if (!doc) return list;
  std::uint32_t cursor = offsetOf(*doc, at);
  // The last analysis, even if one edit old: names rarely change between keystrokes, and waiting
  // for a re-analysis would cost more than the whole completion budget.
  const Program* prog = doc->program.get();
  if (!prog || doc->files.empty()) prog = covering(*doc);
  bool quiet = false;
  std::vector<Token> tokens = tokensBefore(doc->text, scanStart(*doc, cursor), cursor, quiet);
  if (quiet) return list;

  // The word being typed is replaced; context is what precedes it.
  std::size_t end = tokens.size();
  std::uint32_t wordBegin = cursor;
  if (end > 0 && tokens[end - 1].kind == Token::Word && tokens[end - 1].end == cursor) {
    wordBegin = tokens[end - 1].begin;
    --end;
  }
  list.replace = Span{path, doc->lines.toLineColumn(wordBegin, unit_), at};
  auto tokenAt = [&](std::size_t back) -> const Token* { return end >= back ? &tokens[end - back] : nullptr; };

  list.items.reserve(prog ? prog->symbols.size() + 64 : 64);
  Candidates candidates{list, prog, {}};

  // After `X.`: anchors of model X, or the fields of parent.
  if (const Token* dot = tokenAt(1); dot && dot->text == ".") {
    const Token* owner = tokenAt(2);
    if (owner && owner->text == "parent") {
      for (const char* field : parentFields()) candidates.add(field, CompletionKind::Field, "parent container size (m)");
      return list;
    }
    if (owner && owner->kind == Token::Word && prog) {
      const Symbol* model = prog->symbol(prog->lookup(SymbolKind::Model, owner->text));
      if (model && model->info)
        for (const auto& a : model->info->anchors)
          candidates.add(a.name, CompletionKind::Anchor, "anchor of " + model->name,
              "(" + std::to_string(a.position[0]) + ", " + std::to_string(a.position[1]) + ", " +
                  std::to_string(a.position[2]) + ")");
    }
    return list;
  }

  if (end == 0) {  // the start of a declaration
    candidates.add("attr", CompletionKind::Snippet, "attribute", {}, "attr ${1|float,int,bool|} ${2:name} (${3:0}, ${4:1}, ${5:0});", true);
    candidates.add("attr enum", CompletionKind::Snippet, "enum attribute", {}, "attr enum ${1:name} (${2:first}, ${3:second});", true);
    candidates.add("model", CompletionKind::Snippet, "model part", {}, "model ${1:Name} \"${2:path}\";", true);
    candidates.add("include", CompletionKind::Snippet, "include a file", {}, "include \"${1:file.mcl}\";", true);
    candidates.add("start", CompletionKind::Snippet, "start rule", {}, "start ${1:Rule};", true);
    candidates.add("rule", CompletionKind::Snippet, "rule", {}, "${1:Name} -> ${2:render(${3:Model})};", true);
    return list;
  }
  const std::string& first = tokens[0].text;
  if (first == "attr") {
    if (end == 1) {
      for (const char* type : {"int", "float", "bool", "enum"}) candidates.add(type, CompletionKind::Type, "attribute type");
      return list;
    }
    if (openCall(tokens, end).found || std::any_of(tokens.begin(), tokens.begin() + end, [](const Token& t) { return t.text == "("; }))
      candidates.expression();
    return list;
  }
  if (first == "start") {
    if (end == 1) candidates.rules();
    return list;
  }
  if (first == "model" || first == "include") return list;
  std::size_t arrow = end;
  for (std::size_t i = 0; i < end; ++i)
    if (tokens[i].text == "->") {
      arrow = i;
      break;
    }
  OpenCall call = openCall(tokens, end);
  if (arrow == end) {  // the rule's head: a parameter's type where one starts, else nothing to offer
    const Token* before = tokenAt(1);
    if (call.found && before && (before->text == "(" || before->text == ","))
      candidates.parameterTypes();
    return list;
  }
  candidates.parameters = headParameters(tokens, arrow);
  if (const Token* op = tokenAt(1); op && (op->text == "==" || op->text == "!="))
    if (const Token* operand = tokenAt(2);
        operand && operand->kind == Token::Word &&
        (candidates.enumValuesOf(operand->text) || candidates.enumsWithValue(operand->text)))
      return list;
  if (call.found && isBuiltinCallee(call.callee)) {
    std::set<ValueKind> expected;
    for (const auto* o : viableOverloads(call)) expected.insert(o->params[call.argIndex].kind);
    if (expected.empty())
      for (const auto* o : overloadsOf(call.callee))
        if (o->params.size() > call.argIndex) expected.insert(o->params[call.argIndex].kind);
    if (expected.count(ValueKind::Rule)) candidates.rules();
    if (expected.count(ValueKind::Model)) candidates.models(false);
    if (expected.count(ValueKind::Anchor)) candidates.models(true);
    if (expected.count(ValueKind::Finish)) candidates.finishes();
    if (expected.count(ValueKind::Alignment)) candidates.alignments();
    if (expected.count(ValueKind::ShapeKey)) candidates.shapeKeys();
    if (expected.count(ValueKind::Number)) candidates.expression();
    return list;
  }
  if (call.found && prog) {  // `Doors(`: the parameter's kind says what fits
    const ast::RuleDecl* rule = local::ruleDeclOf(prog->symbol(prog->lookup(SymbolKind::Rule, call.callee)));
    if (rule && call.argIndex < rule->params.size() && rule->params[call.argIndex].type == ast::ParamType::Model) {
      candidates.models(false);
      return list;
    }
  }
  if (call.found) {  // inside a maths function, a rule's arguments or parentheses of an expression
    candidates.expression();
    return list;
  }
  const Token* previous = tokenAt(1);
  std::string p = previous ? previous->text : std::string();
  if (p == "->" || p == "," || p == ":") {
    candidates.calls();
    candidates.expression();  // a condition may start here
    return list;
  }
  if (p == "?") {
    candidates.calls();
    return list;
  }
  if (p == ")") return list;  // after a call: `*`, `,`, `;` follow; nothing to complete
  candidates.expression();
  return list;
}

std::optional<SignatureHelpView> Workspace::signatureHelp(const std::string& path, LineColumn at) {
  Document* doc = find(path);
  if (!doc) return std::nullopt;
  std::uint32_t cursor = offsetOf(*doc, at);
  bool quiet = false;
  std::vector<Token> tokens = tokensBefore(doc->text, scanStart(*doc, cursor), cursor, quiet);
  if (quiet) return std::nullopt;
  OpenCall call = openCall(tokens, tokens.size());
  if (!call.found) return std::nullopt;
  SignatureHelpView help;
  help.activeParameter = call.argIndex;
  if (isBuiltinCallee(call.callee)) {
    auto all = overloadsOf(call.callee);
    auto viable = viableOverloads(call);
    for (std::size_t i = 0; i < all.size(); ++i) {
      SignatureView sig{all[i]->label(), all[i]->summary, {}};
      for (const auto& p : all[i]->params) sig.parameters.push_back(p.name);
      help.signatures.push_back(std::move(sig));
      if (!viable.empty() && all[i] == viable.front()) help.activeSignature = static_cast<std::uint32_t>(i);
    }
    return help;
  }
  const Program* prog = doc->program ? doc->program.get() : covering(*doc);
  if (const ast::RuleDecl* rule = local::ruleDeclOf(prog ? prog->symbol(prog->lookup(SymbolKind::Rule, call.callee)) : nullptr)) {
    SignatureView sig{call.callee + "(", rule->doc, {}};
    for (std::size_t i = 0; i < rule->params.size(); ++i) {
      std::string param = std::string(ast::paramTypeName(rule->params[i].type)) + " " + rule->params[i].name;
      sig.label += (i ? ", " : "") + param;
      sig.parameters.push_back(std::move(param));
    }
    sig.label += ")";
    help.signatures.push_back(std::move(sig));
    return help;
  }
  if (const MathFunction* f = findMathFunction(call.callee)) {
    SignatureView sig{std::string(f->name) + "(", f->summary, {}};
    for (std::size_t i = 0; i < f->params.size(); ++i) {
      sig.label += (i ? ", " : "") + std::string(f->params[i]);
      sig.parameters.push_back(f->params[i]);
    }
    sig.label += ")";
    help.signatures.push_back(std::move(sig));
    return help;
  }
  return std::nullopt;
}

}  // namespace mcl::lsp
