// One mistake, one finding. Every example program is checked with one name in one rule body
// mistyped — a rule, model, attribute, shape key, anchor, alignment, `parent` field, maths
// function, built-in call, `index` or `count`, in the root file or in a file it includes — against
// the real parts. The mistyped program must give exactly one error and no warning (code and
// message) that the program as written lacks: what the error explains is not reported again. The
// one exception is a shape-key name in shape(key, …), whose mistyping is a warning by design
// (MCL105): it must give that warning and nothing else.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "memory_loader.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/ast.h"
#include "mcl/lang/builtins.h"

namespace fs = std::filesystem;

namespace {

// Each name is mistyped twice: one character appended, and its last character changed. At most
// this many mutations are checked, spread evenly over all of them, so that the test stays quick.
constexpr std::size_t kMaxMutations = 2000;

struct Site {
  std::string root;  // the program's root file
  std::string path;  // the file that holds the name
  mcl::TextRange range;
  std::string name;
  const char* kind;  // for messages: "rule", "model", "attribute", …
};

const char* siteKind(const mcl::Program& program, const mcl::ast::Expr& e) {
  using mcl::ast::ExprKind;
  using mcl::ast::VariableRole;
  if (e.kind == ExprKind::Name) {
    if (const mcl::Symbol* s = program.symbol(e.symbol))
      return s->kind == mcl::SymbolKind::Rule ? "rule" : s->kind == mcl::SymbolKind::Model ? "model" : "attribute";
    return mcl::findAlignment(e.name) ? "alignment" : "name";
  }
  switch (e.role) {
    case VariableRole::Attribute: {
      const mcl::Symbol* s = program.symbol(e.symbol);
      return s && s->origin == mcl::AttrOrigin::ShapeKey ? "shape-key attribute" : "attribute";
    }
    case VariableRole::Index: return "index";
    case VariableRole::Count: return "count";
    case VariableRole::ShapeKeyName: return "shape-key name";
    default: return "variable";
  }
}

// Every name in the rule bodies of `program`, as it was resolved.
void collectSites(const mcl::Program& program, const std::string& root, std::vector<Site>& out) {
  for (std::size_t f = 0; f < program.trees.size(); ++f) {
    const std::string& path = program.files[f]->path;
    auto add = [&](mcl::TextRange range, const std::string& name, const char* kind) {
      out.push_back({root, path, range, name, kind});
    };
    std::vector<const mcl::ast::Expr*> pending;
    auto walk = [&](const mcl::ast::Expr* e) {
      pending.assign(1, e);
      while (!pending.empty()) {
        const mcl::ast::Expr* x = pending.back();
        pending.pop_back();
        if (!x) continue;
        using mcl::ast::ExprKind;
        switch (x->kind) {
          case ExprKind::Variable:
          case ExprKind::Name: add(x->nameRange(), x->name, siteKind(program, *x)); break;
          case ExprKind::Anchor:
            add(x->nameRange(), x->name, "model");
            add(x->memberRange(), x->member, "anchor");
            break;
          case ExprKind::ParentField: add(x->memberRange(), x->member, "parent field"); break;
          case ExprKind::Call: add(x->nameRange(), x->name, "maths function"); break;
          default: break;
        }
        for (const auto& operand : x->operands) pending.push_back(operand.get());
      }
    };
    for (const auto& decl : program.trees[f].decls) {
      const auto* rule = mcl::ast::as<mcl::ast::RuleDecl>(*decl);
      if (!rule) continue;
      for (const auto& item : rule->items) {
        walk(item.condition.get());
        for (const mcl::ast::Branch* branch : {&item.then, item.otherwise ? &*item.otherwise : nullptr}) {
          if (!branch) continue;
          add(branch->call.calleeRange, branch->call.callee, "built-in call");
          for (const auto& arg : branch->call.args) walk(arg.get());
          walk(branch->quantity.get());
        }
      }
    }
  }
}

// Every word of the program's files and the language's fixed names: a typo must not land on one.
std::set<std::string> takenWords(const mcl::Program& program) {
  std::set<std::string> words{"attr",   "model",  "start",     "parent",         "int",    "float",  "bool",
                              "true",   "false",  "include",   "and",            "or",     "not",    "texture",
                              "index",  "count",  "container", "snap_container", "render", "mirror", "shape",
                              "width",  "height", "length"};
  for (const auto& f : mcl::mathFunctions()) words.insert(f.name);
  for (const auto& a : mcl::alignmentNames()) words.insert(a.name);
  static const std::regex word("[A-Za-z_][A-Za-z0-9_]*");
  for (const auto& file : program.files)
    for (std::sregex_iterator it(file->text.begin(), file->text.end(), word), end; it != end; ++it)
      words.insert(it->str());
  return words;
}

// A typo of `name`: one letter appended, or its last character changed, in the case of the last
// one; the first character, which makes a word a Name or a variable, stays. Never a word the
// program already holds.
std::string typo(const std::string& name, bool append, const std::set<std::string>& taken) {
  const bool upper = std::isupper(static_cast<unsigned char>(name.back()));
  for (const char* letters : {"qzjk", "xvwy"}) {
    for (const char* c = letters; *c; ++c) {
      const char letter = upper ? static_cast<char>(std::toupper(*c)) : *c;
      std::string candidate = name;
      if (append || name.size() < 2) candidate += letter;
      else if (candidate.back() != letter) candidate.back() = letter;
      else continue;
      if (!taken.count(candidate)) return candidate;
    }
  }
  FAIL("no typo of '" << name << "' is free");
  return name;
}

std::string describe(const mcl::Diagnostic& d) { return d.code + ": " + d.message; }

}  // namespace

TEST_CASE("a mistyped name gives one finding, no follow-on warnings", "[cascade]") {
  const fs::path examples = fs::path(MCL_SOURCE_DIR) / "examples";
  mcl::test::MemoryLoader loader;
  std::vector<std::string> roots;
  for (const auto& entry : fs::recursive_directory_iterator(examples)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".mcl") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string path = mcl::normalizePath(entry.path().string());
    loader.files[path] = text.str();
    if (entry.path().parent_path().filename() != "common") roots.push_back(path);
  }
  std::sort(roots.begin(), roots.end());
  REQUIRE(roots.size() >= 5);

  mcl::engine::PartCache parts;
  mcl::AnalysisOptions options;
  options.models = &parts;

  std::map<std::string, std::set<std::string>> baseline;  // per root: "code: message" of each finding
  std::map<std::string, std::set<std::string>> taken;
  std::vector<Site> sites;
  for (const auto& root : roots) {
    auto program = mcl::analyze(root, loader, options);
    INFO(root);
    REQUIRE_FALSE(program->hasErrors());
    for (const auto& d : program->diagnostics) baseline[root].insert(describe(d));
    taken[root] = takenWords(*program);
    collectSites(*program, root, sites);
  }
  REQUIRE(sites.size() > 100);

  const std::size_t mutations = 2 * sites.size();
  const std::size_t stride = (mutations + kMaxMutations - 1) / kMaxMutations;
  std::size_t checked = 0, failed = 0;
  std::map<std::string, std::size_t> checkedByKind;
  for (std::size_t m = 0; m < mutations; m += stride) {
    const Site& site = sites[m / 2];
    std::string& text = loader.files.at(site.path);
    const std::string original = text;
    const std::string mistyped = typo(site.name, m % 2 == 0, taken[site.root]);
    text.replace(site.range.begin, site.range.size(), mistyped);
    auto program = mcl::analyze(site.root, loader, options);
    text = original;
    ++checked;
    ++checkedByKind[site.kind];

    std::vector<std::string> errors, newWarnings;
    for (const auto& d : program->diagnostics) {
      if (d.severity == mcl::Severity::Error) errors.push_back(describe(d));
      else if (!baseline[site.root].count(describe(d))) newWarnings.push_back(describe(d));
    }
    const bool shapeKeyName = std::string(site.kind) == "shape-key name";
    const bool ok = shapeKeyName ? errors.empty() && newWarnings.size() == 1 && newWarnings[0].rfind("MCL105", 0) == 0
                                 : errors.size() == 1 && newWarnings.empty();
    if (ok) continue;
    ++failed;
    std::string findings;
    for (const auto& e : errors) findings += "\n  error " + e;
    for (const auto& w : newWarnings) findings += "\n  new warning " + w;
    const auto at = program->findFile(site.path);
    const auto line = at ? program->file(*at).lines.toLineColumn(site.range.begin, mcl::ColumnUnit::Utf8Bytes).line + 1 : 0;
    UNSCOPED_INFO(fs::relative(site.path, MCL_SOURCE_DIR).string()
                  << ":" << line << ": " << site.kind << " '" << site.name << "' -> '" << mistyped << "' (program "
                  << fs::path(site.root).filename().string() << ")" << findings);
  }
  std::string kinds;
  for (const auto& [kind, count] : checkedByKind) kinds += (kinds.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
  WARN(checked << " mutations of " << sites.size() << " names checked (" << kinds << "), " << failed
               << " not with exactly one finding");
  CHECK(failed == 0);
}
