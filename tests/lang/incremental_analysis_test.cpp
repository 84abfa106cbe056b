// reanalyze() (as the language server runs it, edit after edit) must give exactly what a fresh
// analyze() gives: the same findings, symbols, uses, call graph and resolution of every name.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

#include "analysis_internal.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/model_info.h"
#include "mcl/lang/passes.h"
#include "memory_loader.h"
#include "read_file.h"

namespace fs = std::filesystem;

namespace {

// An edit as a user makes it: the first `from` in the text becomes `to`.
void replaceFirst(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
}

// The check passes the last analysis ran, comma-separated in table order.
std::string passesRun(const mcl::Program& program) {
  std::string names;
  for (const char* pass : program.memo->passesRun) names += (names.empty() ? "" : ",") + std::string(pass);
  return names;
}

std::string where(const mcl::SourceLocation& at) {
  return std::to_string(at.file) + ":" + std::to_string(at.range.begin) + "-" + std::to_string(at.range.end);
}

// A symbol as the description names it: by kind and name, not by id. A patched program keeps
// its symbols' ids where a fresh analysis numbers them in declaration order (a rule that came is
// added at the end; docs/architecture.md, "Symbol ids").
struct SymbolNames {
  const mcl::Program* program = nullptr;
  std::string operator()(mcl::SymbolId id) const {
    if (id == mcl::kNoSymbol) return "-";
    if (id >= program->symbols.size()) return "bad" + std::to_string(id);
    const auto& s = program->symbols[id];
    return std::to_string(int(s.kind)) + ":" + s.name;
  }
};

void describe(std::ostringstream& out, const mcl::ast::Expr& e, const SymbolNames& name) {
  mcl::ast::forEachExpr(e, [&](const mcl::ast::Expr& x) {
    out << " e" << x.range().begin << ":" << static_cast<int>(x.role) << "/" << name(x.symbol) << "/" << (x.function != nullptr)
        << "/" << x.parameter << "/" << x.enumValue;
  });
}

void describe(std::ostringstream& out, const mcl::ast::Branch& b, const SymbolNames& name) {
  const auto& c = b.call;
  out << " call " << c.callee << "@" << c.range.begin << " o=" << (c.overload ? c.overload->label() : "-") << " r=" << name(c.rule)
      << " m=" << name(c.model) << " a=" << c.anchor << " al=" << int(c.align[0]) << int(c.align[1]) << int(c.align[2])
      << " " << int(c.firstAlignArg) << "+" << int(c.alignCount) << " mp=" << c.modelParameter << " ra=" << c.ruleArg;
  for (const auto& arg : c.args)
    if (arg) describe(out, *arg, name);
  if (b.quantity) describe(out, *b.quantity, name);
}

// Everything analysis produces, as text, so that two programs compare with one CHECK.
std::string describe(const mcl::Program& program) {
  std::ostringstream out;
  const SymbolNames name{&program};
  for (const auto& d : program.diagnostics) {
    out << d.code << " " << where(d.where) << " " << d.message << "\n";
    for (const auto& n : d.notes) out << "  note " << (n.where.file == mcl::kNoFile ? "-" : where(n.where)) << " " << n.message << "\n";
    for (const auto& f : d.fixes) {
      out << "  fix " << f.title;
      for (const auto& e : f.edits) out << " " << where(e.where) << "=" << e.newText;
      out << "\n";
    }
  }
  // In declaration order (built-ins, which have no place, first; shape keys, which have none
  // either, last, by name): the order of a fresh analysis.
  std::vector<std::size_t> order(program.symbols.size());
  for (std::size_t id = 0; id < order.size(); ++id) order[id] = id;
  auto key = [&](std::size_t id) {
    const auto& s = program.symbols[id];
    const int group = s.origin == mcl::AttrOrigin::BuiltIn ? 0 : s.origin == mcl::AttrOrigin::ShapeKey ? 2 : 1;
    return std::make_tuple(group, s.definition.file, s.definition.range.begin, s.name);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (const std::size_t id : order) {
    const auto& s = program.symbols[id];
    out << "symbol " << name(mcl::SymbolId(id)) << " def " << where(s.definition) << " values";
    for (const auto& value : s.enumValues) out << " " << value;
    out << " uses";
    for (const auto& use : s.uses) out << " " << where(use);
    out << " reachable " << (id < program.reachable.size() && program.reachable[id]) << " calls";
    if (id < program.callsOf.size())
      for (const auto& site : program.callsOf[id]) out << " " << site.call->callee << "@" << site.call->range.begin << " by " << name(site.caller);
    out << "\n";
  }
  out << "start " << name(program.start) << " tables " << (program.callsOf.size() == program.symbols.size()) << "\n";
  for (const auto& tree : program.trees) {
    out << "file " << tree.file << "\n" << mcl::ast::dump(tree);
    for (const auto& decl : tree.decls) {
      if (const auto* start = mcl::ast::as<mcl::ast::StartDecl>(*decl)) out << "start -> " << name(start->rule) << "\n";
      if (const auto* attr = mcl::ast::as<mcl::ast::AttrDecl>(*decl))
        for (const auto& arg : attr->args) describe(out, *arg, name);
      if (const auto* rule = mcl::ast::as<mcl::ast::RuleDecl>(*decl)) {
        for (const auto& item : rule->items) {
          if (item.condition) describe(out, *item.condition, name);
          describe(out, item.then, name);
          if (item.otherwise) describe(out, *item.otherwise, name);
        }
        out << "\n";
      }
    }
  }
  for (std::size_t f = 0; f < program.files.size(); ++f) {
    for (std::uint32_t offset = 0; offset < program.files[f]->text.size(); offset += 7) {
      if (auto hit = program.symbolAt(static_cast<mcl::FileId>(f), offset)) out << "at " << offset << " " << name(hit->symbol);
      if (auto anchor = program.anchorAt(static_cast<mcl::FileId>(f), offset)) out << "anchor " << offset << " " << anchor->anchor;
    }
  }
  return out.str();
}

// A program of some size with every kind of dependency between rules, attributes and models.
std::string generated(int rules) {
  std::string text = "attr float power (0, 1, 0.5);\nattr int seats (2, 9, 4);\nattr bool sporty (true);\n"
                     "model Body \"parts/body\";\nmodel Wheel \"parts/wheel\";\nstart R0;\n";
  for (int i = 0; i < rules; ++i) {
    const std::string next = i + 1 < rules ? "R" + std::to_string(i + 1) : "Leaf";
    text += "// Rule " + std::to_string(i) + "\nR" + std::to_string(i) + " -> power > 0.3 ? container(1, parent.height / 2, 1, Left, " +
            next + ") : render(Body),\n    sporty ? render(Wheel) * seats : container(" + next + "),\n    shape(round, power / seats);\n";
  }
  text += "Leaf -> render(Wheel);\n";
  return text;
}

// Applies one random edit: type or delete a character, or replace a word with another one.
void randomEdit(std::string& text, std::mt19937& random) {
  static const char* words[] = {"power", "seats", "sporty", "Body", "Wheel", "R1", "R2", "Leaf", "0.5", "(", ")",
                                ",", ";", "?", ":", "render", "container", "snap_container", "Bodyy", "attr int extra (1, 3);\n",
                                "model Extra \"parts/extra\";\n", "R5 -> render(Body);\n", "// note\n", "start R1;\n"};
  const std::size_t at = text.empty() ? 0 : random() % text.size();
  switch (random() % 4) {
    case 0: text.insert(at, 1, "abcxyz R(),;.:?*-+ \n"[random() % 20]); break;
    case 1:
      if (!text.empty()) text.erase(at, 1 + random() % 3);
      break;
    case 2: text.insert(at, words[random() % (sizeof words / sizeof *words)]); break;
    default: {
      // Replace the word at `at` (if any) with another word: renames, typos, fixes.
      std::size_t begin = at, end = at;
      auto isWord = [&](std::size_t k) { return k < text.size() && (std::isalnum(static_cast<unsigned char>(text[k])) || text[k] == '_'); };
      while (begin > 0 && isWord(begin - 1)) --begin;
      while (isWord(end)) ++end;
      text.replace(begin, end - begin, words[random() % (sizeof words / sizeof *words)]);
      break;
    }
  }
}

// The random tests' seed: fixed, so that CI is reproducible, unless MCL_TEST_SEED chooses
// another (docs/hacking.md: hunting with many seeds).
bool seedChosen() {
  const char* chosen = std::getenv("MCL_TEST_SEED");
  return chosen && *chosen;
}
std::uint32_t seedOr(std::uint32_t fixed) {
  return seedChosen() ? static_cast<std::uint32_t>(std::strtoul(std::getenv("MCL_TEST_SEED"), nullptr, 10)) : fixed;
}

std::ptrdiff_t findingsWithCode(const mcl::Program& program, const char* code) {
  return std::count_if(program.diagnostics.begin(), program.diagnostics.end(),
                       [&](const mcl::Diagnostic& d) { return d.code == code; });
}

// The first line where two descriptions differ, for a readable failure.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string lx, ly;
  for (int line = 1;; ++line) {
    const bool gx = static_cast<bool>(std::getline(x, lx)), gy = static_cast<bool>(std::getline(y, ly));
    if (!gx && !gy) return "no difference";
    if (lx != ly || gx != gy) return "line " + std::to_string(line) + ":\n  reanalysed: " + lx + "\n  fresh:      " + ly;
  }
}

// Requires that the reanalysed program describes exactly as a fresh analysis does.
#define REQUIRE_SAME_AS_FRESH(incremental, fresh)                   \
  do {                                                               \
    const std::string reanalysed = describe(incremental);            \
    const std::string expected = describe(fresh);                    \
    INFO(firstDifference(reanalysed, expected));                     \
    REQUIRE(reanalysed == expected);                                 \
  } while (false)

// A one-file program reanalysed after each edit of its text, as the language server does.
// `models`, if given, describes the parts.
struct EditedProgram {
  explicit EditedProgram(std::string source, mcl::ModelProvider* models = nullptr) {
    options.models = models;
    text = std::move(source);
    program = mcl::reanalyze(nullptr, "/p/main.mcl", buffers, options);
  }
  // Reanalyses the text as it is now, requires a fresh analysis' result, says whether it patched.
  bool reanalyse(const std::string& what) {
    program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers, options);
    INFO(what);
    REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers, options));
    return program->memo->patched;
  }
  // The first `from` in the text becomes `to`, then as reanalyse().
  bool edit(const std::string& from, const std::string& to) {
    replaceFirst(text, from, to);
    return reanalyse("'" + from + "' -> '" + to + "'");
  }
  mcl::AnalysisOptions options;
  mcl::test::MemoryLoader buffers;
  std::string& text = buffers.files["/p/main.mcl"];
  std::unique_ptr<mcl::Program> program;
};

}  // namespace

TEST_CASE("reanalysis equals a fresh analysis after every edit", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  buffers.files["/p/main.mcl"] =
      "include \"wheels.mcl\";\nattr float power (0, 1);\nmodel Body \"body\";\nstart Car;\n"
      "Car -> render(Body), power > 0.5 ? container(Wheels) : container(Wheel);\n";
  buffers.files["/p/wheels.mcl"] = "Wheels -> container(Wheel) * 4;\nWheel -> render(Body);\n";

  const std::vector<std::pair<std::string, std::string>> edits = {
      {"/p/main.mcl", "Car -> render(Body), power > 0.5 ? container(Wheelz) : container(Wheel);\n"},
      {"/p/wheels.mcl", "Wheels -> container(Wheel) * 4;\nWheel -> render(Body), render(Cody);\n"},
      {"/p/main.mcl", "Car -> render(Body), power > 0.5 ? container(Wheels) : container(Wheel;\n"},
      {"/p/main.mcl", "Car -> render(Body), power > 0.5 ? container(Wheels) : container(Wheel);\n"},
  };
  auto incremental = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
  for (const auto& [path, lastLine] : edits) {
    std::string& text = buffers.files[path];
    std::size_t cut = path == "/p/main.mcl" ? text.find("Car ->") : text.find("Wheels ->");
    text = text.substr(0, cut) + lastLine;
    incremental = mcl::reanalyze(incremental.get(), "/p/main.mcl", buffers);
    INFO(text);
    REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
  }
}

TEST_CASE("reanalysis equals a fresh analysis after edits of parameters, arguments and enum values", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  const std::string original =
      "attr enum style (sedan, coupe, wagon) = coupe;\nmodel Body \"body\";\nstart Car;\n"
      "Car -> style == coupe ? container(Part(Body, 2, true)) : rotate(30, Part(Body, 1, false));\n"
      "Part(model part, int copies, bool snapped) -> render(part), snapped ? snap_container(part.hook, Tip(1)),\n"
      "    container(Tip(copies)) * copies;\n"
      "Tip(float size) -> container(size, size, size, Bottom, Show(Body));\nShow(model m) -> render(m);\n";
  // Each edit replaces the first occurrence of `from` in the text as it is then.
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"int copies, bool", "int copies, float snapped, bool"},  // a parameter added: arity changes
      {"int copies, float snapped, bool", "int copies, bool"},
      {"bool snapped)", "bool snaped)"},                          // a parameter renamed: its use unknown
      {"bool snaped)", "bool snapped)"},
      {"Part(Body, 2, true)", "Part(Body, 2)"},                    // an argument dropped
      {"Part(Body, 2)", "Part(2, Body, true)"},                    // arguments of the wrong kind
      {"Part(2, Body, true)", "Part(Body, 2, true)"},
      {"Tip(copies)", "Tip(copies * 2"},                           // a syntax error in an argument list
      {"Tip(copies * 2", "Tip(copies * 2)"},
      {"(sedan, coupe, wagon)", "(sedan, wagon)"},                  // a value removed: the default is unknown
      {"(sedan, wagon)", "(sedan, wagon, coupe, coupe)"},           // a value twice
      {"(sedan, wagon, coupe, coupe)", "(sedan, coupe, wagon)"},
      {"style == coupe", "style == cupe"},                         // a misspelt value
      {"style == cupe", "style == coupe"},
      {"rotate(30,", "rotate(0, 30, 0,"},
      // A rule header of its own after a ';', and a word before an arrow: one rule more, every
      // later symbol renumbered in the bodies with parameters taken over.
      {"Part(Body, 1, false));\n", "Part(Body, 1, false));\nx\n"},
      {"Part(Body, 1, false));\nx\n", "Part(Body, 1, false));\n"},
      {"Show(model m) ->", "Show(model m) x ->"},
      {"Show(model m) x ->", "Show(model m) ->"},
      {"Car ->", "Car x ->"},
      {"Car x ->", "Car ->"},
  };
  buffers.files["/p/main.mcl"] = original;
  auto incremental = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
  for (const auto& [from, to] : edits) {
    std::string& text = buffers.files["/p/main.mcl"];
    replaceFirst(text, from, to);
    incremental = mcl::reanalyze(incremental.get(), "/p/main.mcl", buffers);
    INFO(text);
    REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
  }
}

TEST_CASE("reanalysis follows what callers pass to parameters into the bodies taken over", "[analysis][incremental]") {
  // Tip's body never changes, but its findings do: they read the hull of what Car passes.
  mcl::test::MemoryLoader buffers;
  buffers.files["/p/main.mcl"] =
      "attr float power (0, 1);\nmodel Body \"body\";\nstart Car;\n"
      "Car -> container(Tip(2)), container(Tip(3)), container(Other);\n"
      "Other -> render(Body);\n"
      "Tip(float size) -> size > 1 ? render(Body), container(1 / size, 1, 1, Other);\n";
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"Tip(3)", "Tip(power)"},      // size in [0, 2]: no longer always > 1, 1 / size may divide by 0
      {"Tip(power)", "Tip(powr)"},   // an unknown value: nothing concluded
      {"Tip(powr)", "Tip(3)"},
      {"render(Body);\nTip", "render(Body), container(Tip(0.5));\nTip"},  // a call in another rule
      {"container(Other);", "container(Oth);"},  // an unknown rule: any call may pass anything
      {"container(Oth);", "container(Other);"},
  };
  auto incremental = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
  auto has = [](const mcl::Program& p, const std::string& code) {
    return std::any_of(p.diagnostics.begin(), p.diagnostics.end(), [&](const mcl::Diagnostic& d) { return d.code == code; });
  };
  CHECK(has(*incremental, "MCL104"));  // size in [2, 3]: always > 1
  for (const auto& [from, to] : edits) {
    std::string& text = buffers.files["/p/main.mcl"];
    replaceFirst(text, from, to);
    incremental = mcl::reanalyze(incremental.get(), "/p/main.mcl", buffers);
    INFO(text);
    REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
    if (to == "Tip(power)") CHECK(has(*incremental, "MCL109"));
    if (to == "Tip(powr)") CHECK_FALSE(has(*incremental, "MCL104"));
  }
}

TEST_CASE("reanalysis equals a fresh analysis through random edits", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  buffers.files["/p/main.mcl"] = generated(12);
  std::mt19937 random(seedOr(7));
  std::size_t takenOver = 0;
  auto incremental = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  CHECK(incremental->memo->patchable);
  for (int step = 0; step < 300; ++step) {
    randomEdit(buffers.files["/p/main.mcl"], random);
    incremental = mcl::reanalyze(incremental.get(), "/p/main.mcl", buffers);
    INFO("seed " << seedOr(7) << ", after edit " << step);
    REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze("/p/main.mcl", buffers));
    takenOver += incremental->memo->rulesTakenOver;
  }
  // The fixed seed's edits exercise taking facts over, not only resolving (another seed's may not).
  if (!seedChosen()) CHECK(takenOver > 100);
}

TEST_CASE("reanalysis of the examples equals a fresh analysis through random edits", "[analysis][incremental]") {
  const fs::path examples = fs::path(MCL_SOURCE_DIR) / "examples";
  for (const char* root : {"hatchback/hatchback.mcl", "pickup/pickup.mcl", "thesis/fig4_2.mcl", "van/van.mcl"}) {
    const std::string path = (examples / root).string();
    REQUIRE(fs::exists(path));
    mcl::test::MemoryLoader buffers;
    for (const auto& entry : fs::recursive_directory_iterator(examples))
      if (entry.path().extension() == ".mcl") buffers.files[entry.path().string()] = mcl::test::readFile(entry.path());
    std::mt19937 random(seedOr(11));
    auto incremental = mcl::reanalyze(nullptr, path, buffers);
    for (int step = 0; step < 60; ++step) {
      randomEdit(buffers.files[path], random);
      incremental = mcl::reanalyze(incremental.get(), path, buffers);
      INFO(root << ", seed " << seedOr(11) << ", after edit " << step);
      REQUIRE_SAME_AS_FRESH(*incremental, *mcl::analyze(path, buffers));
    }
  }
}

TEST_CASE("reanalysis takes unchanged declarations over instead of parsing them", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  buffers.files["/p/main.mcl"] = generated(50);
  auto first = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  const mcl::ast::Decl* lastRule = first->trees[0].decls.back().get();
  // Typing in the middle moves the rules after it; they are the same objects, shifted.
  std::string& text = buffers.files["/p/main.mcl"];
  text.insert(text.find("R25 ->"), "  ");
  auto second = mcl::reanalyze(first.get(), "/p/main.mcl", buffers);
  CHECK(second->trees[0].decls.back().get() == lastRule);
  CHECK(lastRule->range.end == text.size() - 1);
  // Nothing the rule bodies depend on changed: none but the edited one is resolved again.
  CHECK(second->memo->rulesTakenOver == 50);
  REQUIRE_SAME_AS_FRESH(*second, *mcl::analyze("/p/main.mcl", buffers));

  // A changed attribute range changes what the checks of every body using it find: those are
  // resolved again, Leaf (which does not use it) is taken over.
  text.replace(text.find("(0, 1, 0.5)"), 11, "(0, 2, 0.5)");
  auto third = mcl::reanalyze(second.get(), "/p/main.mcl", buffers);
  CHECK(third->memo->rulesTakenOver == 1);
  REQUIRE_SAME_AS_FRESH(*third, *mcl::analyze("/p/main.mcl", buffers));
}

// Found with MCL_TEST_SEED=21: a rule that an edit makes a duplicate (MCL008) kept its calls in
// the call graph, so a rule reachable only through it was not reported unreachable.
TEST_CASE("a rule that becomes a second definition leaves the call graph", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  std::string& text = buffers.files["/p/main.mcl"];
  text = "model Body \"parts/body\";\nstart R0;\nR0 -> container(R1);\nR1 -> container(R2);\nR2 -> render(Body);\n";
  auto first = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  REQUIRE(findingsWithCode(*first, "MCL101") == 0);
  text.insert(text.find("R1 ->"), "R1 -> render(Body);\n");  // now the first R1; the old one is the second
  auto second = mcl::reanalyze(first.get(), "/p/main.mcl", buffers);
  CHECK(findingsWithCode(*second, "MCL101") == 1);  // R2, called only by the second definition
  REQUIRE_SAME_AS_FRESH(*second, *mcl::analyze("/p/main.mcl", buffers));
  text.erase(text.find("R1 -> render(Body);\n"), 20);
  auto third = mcl::reanalyze(second.get(), "/p/main.mcl", buffers);
  CHECK(findingsWithCode(*third, "MCL101") == 0);
  REQUIRE_SAME_AS_FRESH(*third, *mcl::analyze("/p/main.mcl", buffers));
}

TEST_CASE("a changed attribute declaration resolves again only the rules that use it", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  std::string text = "attr float power (0, 1, 0.5);\nattr float wear (0, 1, 0.5);\nmodel Body \"parts/body\";\nstart R0;\n";
  for (int i = 0; i < 10; ++i) {
    const std::string next = i + 1 < 10 ? "R" + std::to_string(i + 1) : "Leaf";
    text += "R" + std::to_string(i) + " -> " + (i == 3 ? "wear" : "power") + " > 0.5 ? container(" + next +
            ") : render(Body);\n";
  }
  text += "Leaf -> render(Body);\n";
  buffers.files["/p/main.mcl"] = text;
  auto first = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  REQUIRE(findingsWithCode(*first, "MCL104") == 0);

  // `wear` can no longer exceed 0.5: R3's condition is constant. R3 alone is resolved again.
  std::string& edited = buffers.files["/p/main.mcl"];
  edited.replace(edited.find("(0, 1, 0.5);\nmodel"), 11, "(0, 0.4, 0.2)");
  auto second = mcl::reanalyze(first.get(), "/p/main.mcl", buffers);
  CHECK(second->memo->patched);
  CHECK(second->memo->rulesTakenOver == 10);  // R0…R9 and Leaf but R3
  CHECK(findingsWithCode(*second, "MCL104") == 1);
  REQUIRE_SAME_AS_FRESH(*second, *mcl::analyze("/p/main.mcl", buffers));

  // Its type changes (a bool cannot be compared with a number): again R3 alone.
  edited.replace(edited.find("attr float wear (0, 0.4, 0.2)"), 29, "attr bool wear");
  auto third = mcl::reanalyze(second.get(), "/p/main.mcl", buffers);
  CHECK_FALSE(third->memo->patched);  // a bool may change which overload a call takes
  CHECK(third->memo->rulesTakenOver == 10);
  CHECK(third->hasErrors());
  REQUIRE_SAME_AS_FRESH(*third, *mcl::analyze("/p/main.mcl", buffers));

  // A declaration renamed is a new name: every rule is resolved again.
  edited.replace(edited.find("attr bool wear"), 14, "attr float tear (0, 1)");
  auto fourth = mcl::reanalyze(third.get(), "/p/main.mcl", buffers);
  CHECK(fourth->memo->rulesTakenOver == 0);
  REQUIRE_SAME_AS_FRESH(*fourth, *mcl::analyze("/p/main.mcl", buffers));
}

TEST_CASE("edits of attribute declarations patch the rules that use them and equal fresh analyses", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  std::string& text = buffers.files["/p/main.mcl"];
  text = generated(20);
  std::mt19937 random(seedOr(11));
  auto program = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  std::size_t patched = 0;
  const int steps = 150;
  // Typing in the argument lists: digits, signs, commas and parentheses, so that ranges become
  // empty or invalid, defaults leave their range, and declarations break and heal again.
  const char* typed[] = {"0", "1", "9", ".", "-", ",", " ", "(", ")", "true", "2"};
  for (int step = 0; step < steps; ++step) {
    const char* attrs[] = {"attr float power (", "attr int seats (", "attr bool sporty ("};
    const std::size_t begin = text.find(attrs[random() % 3]);
    const std::size_t open = text.find('(', begin), close = text.find(';', begin);
    const std::size_t at = open + 1 + random() % (close - open);
    // Typed or deleted, then undone (a user's keystroke and its undo), so that each edit meets
    // a well-formed program.
    const std::string before = text;
    if (random() % 2) text.insert(at, typed[random() % (sizeof typed / sizeof *typed)]);
    else if (at < close) text.erase(at, 1);
    for (int half = 0; half < 2; ++half) {
      program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
      patched += program->memo->patched;
      INFO("step " << step << (half ? " (undone)" : ""));
      REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
      text = before;
    }
  }
  CHECK(patched > steps / 2);  // the edits that keep every declaration well-formed
}

TEST_CASE("an edit inside one rule body patches the earlier program", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  std::string& text = buffers.files["/p/main.mcl"];
  text = generated(40);
  auto program = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  auto edit = [&](const std::string& from, const std::string& to, std::size_t near) {
    const std::size_t at = text.find(from, text.find("R" + std::to_string(near) + " ->"));
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
    INFO("'" << from << "' -> '" << to << "' in R" << near);
    REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
    return program->memo->patched;
  };
  // Typing in numbers, alignments and spaces: what the rest of the program sees stays the same.
  CHECK(edit("0.3", "0.35", 20));
  CHECK(edit("0.35", "0.3", 20));
  CHECK(edit("Left", "Right", 5));
  CHECK(edit("parent.height / 2", "parent.height  /  3", 31));
  // A finding that appears and goes inside the body (a division by zero) is the body's own.
  CHECK(edit("power / seats", "power / seats / 0", 12));
  CHECK(edit("power / seats / 0", "power / seats", 12));
  // Other names used, each still used somewhere: the graph checks' findings stay as they were.
  // Only the passes that read where names are used run again (naming: its fixes list every use).
  CHECK(edit("power > 0.3", "seats > 3", 7));
  CHECK(passesRun(*program) == "naming");
  // Typing inside a number changes no fact: no check pass runs again.
  CHECK(edit("0.3", "0.35", 21));
  CHECK(passesRun(*program).empty());
  CHECK(edit("0.35", "0.3", 21));
  // What the graph checks read changes (a call, a render): patched, and those checks run again.
  CHECK(edit("container(R21)", "container(Leaf)", 20));
  CHECK(program->memo->ran("graph"));
  CHECK(program->memo->ran("models"));
  CHECK_FALSE(program->memo->ran("unused"));
  CHECK(edit("render(Body)", "render(Wheel)", 9));
  CHECK(program->memo->ran("graph"));
  CHECK(program->memo->ran("unused"));
  CHECK(edit("container(Leaf)", "container(R21)", 20));
  // A call of an unknown rule (an error in the body, a subtree that may render anything).
  CHECK(edit("container(R22)", "container(R2x)", 21));
  CHECK(edit("container(R2x)", "container(R22)", 21));
  // A syntax error in the body, and its repair (the graph checks run again: a broken rule may
  // render anything, and names in its text count as used).
  CHECK(edit("shape(round, power", "shape(round power", 3));
  CHECK(program->memo->ran("graph"));
  CHECK(program->memo->ran("unused"));
  // A broken rule is parsed again at every edit: with an edit in the rule after it, the two are
  // one run of rules, patched together.
  CHECK(edit("render(Wheel) * seats", "render(Wheel) * * seats", 4));
  CHECK(edit("shape(round power", "shape(round, power", 3));
  CHECK(edit("render(Wheel) * * seats", "render(Wheel) * seats", 4));
  // A parenthesis left open, and closed again.
  CHECK(edit("container(R5),", "container(R5,", 4));
  CHECK(edit("container(R5,", "container(R5),", 4));
  // Two broken rules, two apart: the run from one to the other (at most four rules) is patched.
  CHECK(edit("render(Body)", "render(Body", 6));
  CHECK(edit("render(Body)", "render(Body", 8));
  CHECK(edit("render(Body", "render(Body)", 6));
  CHECK(edit("render(Body", "render(Body)", 8));
  // Farther apart, the second error is in no rule parsed again: the whole analysis runs.
  CHECK(edit("render(Body)", "render(Body", 6));
  CHECK_FALSE(edit("render(Body)", "render(Body", 16));
  CHECK_FALSE(edit("render(Body", "render(Body)", 6));
  CHECK(edit("render(Body", "render(Body)", 16));
  CHECK(edit("0.3", "0.4", 33));
  // A name that was unused gets its first use, and loses it again (MCL103 goes and comes back).
  text.insert(text.find("attr bool sporty"), "attr float spare (0, 1, 0.5);\n");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  CHECK(edit("power > 0.3", "spare > 0.3", 14));
  CHECK(program->memo->ran("unused"));
  CHECK_FALSE(program->memo->ran("graph"));
  CHECK(edit("spare > 0.3", "power > 0.3", 14));
  CHECK(edit("power > 0.3", "seats > 3", 15));
  // An unknown variable may mean any attribute: while it is there, 'spare' is not "never used".
  CHECK(edit("power > 0.3", "powr > 0.3", 16));
  CHECK(program->memo->ran("unused"));
  CHECK(findingsWithCode(*program, "MCL103") == 0);
  CHECK(edit("powr > 0.3", "power > 0.3", 16));
  CHECK(findingsWithCode(*program, "MCL103") == 1);
  // A render of an unknown model may render any model, a call of an unknown function run any rule.
  CHECK(edit("render(Wheel) * seats", "render(Wheal) * seats", 17));
  CHECK(edit("render(Wheal) * seats", "render(Wheel) * seats", 17));
  CHECK(edit("container(R19)", "contaner(R19)", 18));
  CHECK(edit("contaner(R19)", "container(R19)", 18));
  // A cycle nothing can stop (MCL017, with notes in other rules) appears and goes again.
  CHECK(edit("container(R11)", "container(R11), container(R5)", 10));
  CHECK(edit("container(R11), container(R5)", "container(R11)", 10));
  // An attribute declaration that becomes an error and is repaired: its range is unknown meanwhile,
  // so the rules that use it are resolved again (no division by zero is concluded from it).
  text.replace(text.find("attr int seats (2, 9, 4)"), 24, "attr int seats (9, 2, 4)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  CHECK(findingsWithCode(*program, "MCL109") == 0);
  text.replace(text.find("attr int seats (9, 2, 4)"), 24, "attr int seats (0, 9, 4)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  CHECK(findingsWithCode(*program, "MCL109") > 0);
  text.replace(text.find("attr int seats (0, 9, 4)"), 24, "attr int seats (2, 9, 4)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  // An attribute's range: the rules using it are patched in place.
  text.replace(text.find("attr float power (0, 1, 0.5)"), 28, "attr float power (0, 2, 0.5)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  CHECK(program->memo->patched);
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  // Its default alone: a body reads an attribute's type and interval, not its default, so no
  // body is resolved again.
  text.replace(text.find("attr float power (0, 2, 0.5)"), 28, "attr float power (0, 2, 0.75)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  CHECK(program->memo->patched);
  CHECK(program->memo->rulesTakenOver == program->memo->rules.size());
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  // A default outside the range is a finding of the declaration, which leaves the range unknown
  // to its uses: those are resolved again.
  text.replace(text.find("attr float power (0, 2, 0.75)"), 29, "attr float power (0, 2, 7)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  CHECK(program->memo->rulesTakenOver < program->memo->rules.size());
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  text.replace(text.find("attr float power (0, 2, 7)"), 26, "attr float power (0, 2, 0.5)");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  CHECK(program->memo->rulesTakenOver < program->memo->rules.size());
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  // Facts taken over after patches still land where their rules are now (a new attribute
  // declaration takes the whole analysis).
  text.insert(text.find("R30 ->"), "attr float later (0, 1, 0.5);\n");
  program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
  CHECK_FALSE(program->memo->patched);
  REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
  CHECK(edit("0.3", "0.31", 35));
}

TEST_CASE("a renamed rule patches the earlier program, the rules naming it resolved again", "[analysis][incremental]") {
  EditedProgram edited(generated(40));
  std::string& text = edited.text;
  const std::unique_ptr<mcl::Program>& program = edited.program;
  auto reanalyse = [&](const std::string& what) { return edited.reanalyse(what); };
  // The declaration's name (or the text just after it) at `from` becomes `to`.
  auto rename = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find("\n" + from + " ->");
    REQUIRE(at != std::string::npos);
    text.replace(at + 1, from.size(), to);
    return reanalyse("rule " + from + " renamed " + to);
  };
  auto edit = [&](const std::string& from, const std::string& to, std::size_t near) {
    const std::size_t at = text.find(from, text.find("R" + std::to_string(near) + " ->"));
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    return reanalyse("'" + from + "' -> '" + to + "' in R" + std::to_string(near));
  };
  // To a free name: its caller's calls become unknown (so no rule is known to be unreachable),
  // and back: they resolve again.
  CHECK(rename("R20", "R2x0"));
  CHECK(program->memo->ran("graph"));
  CHECK(findingsWithCode(*program, "MCL002") == 2);
  CHECK(rename("R2x0", "R20"));
  CHECK(findingsWithCode(*program, "MCL002") == 0);
  // A rule that calls itself, under its old name and its new one.
  CHECK(edit("container(R9)", "container(R8)", 8));
  CHECK(rename("R8", "Again"));
  replaceFirst(text, "Again -> power > 0.3 ? container(1, parent.height / 2, 1, Left, R9)",
               "Again -> power > 0.3 ? container(1, parent.height / 2, 1, Left, Again)");
  CHECK(reanalyse("a call of the new name in Again"));
  CHECK(rename("Again", "R8"));
  CHECK(edit("container(R8)", "container(R9)", 8));
  CHECK(edit("Left, Again)", "Left, R9)", 8));
  // Calls of a name no rule has yet resolve when a rule takes it; renames that change
  // reachability (R31 and what it calls is reached through the new name only).
  CHECK(edit("container(R31)", "container(Spare)", 30));
  CHECK(edit("container(1, parent.height / 2, 1, Left, R31)", "container(1, parent.height / 2, 1, Left, Spare)", 30));
  CHECK(findingsWithCode(*program, "MCL002") == 2);
  CHECK(rename("R31", "Spare"));
  CHECK(findingsWithCode(*program, "MCL002") == 0);
  CHECK(findingsWithCode(*program, "MCL101") == 0);
  CHECK(rename("Spare", "R31"));
  CHECK(findingsWithCode(*program, "MCL002") == 2);
  CHECK(rename("R31", "Spare"));
  // A rule nothing calls is unreachable under its old name and its new one.
  replaceFirst(text, "Leaf ->", "Orphan -> render(Body);\nLeaf ->");
  CHECK(reanalyse("a rule added"));  // a run of rules: the new one and the one it was typed before
  CHECK(findingsWithCode(*program, "MCL101") == 1);
  CHECK(rename("Orphan", "Lonely"));
  CHECK(findingsWithCode(*program, "MCL101") == 1);
  CHECK(rename("Lonely", "Orphan"));
  // A name the naming check refuses (lower case), and back.
  CHECK(rename("R33", "r33"));
  CHECK(findingsWithCode(*program, "MCL018") == 1);
  CHECK(rename("r33", "R33"));
  // While another rule searches the names for a "did you mean", a rename changes its candidates:
  // that rule is resolved again too.
  CHECK(edit("container(R26)", "container(R26q)", 25));
  CHECK(rename("R36", "R26qq"));
  CHECK(rename("R26qq", "R36"));
  CHECK(edit("container(R26q)", "container(R26)", 25));
  // To a taken name: a second definition, analysed in full, and back.
  CHECK_FALSE(rename("R12", "R13"));
  CHECK(findingsWithCode(*program, "MCL008") == 1);
  CHECK_FALSE(rename("R13", "R12"));
  CHECK(rename("R12", "R1x2"));
  CHECK(rename("R1x2", "R12"));
  // The start rule is named outside every body: analysed in full.
  CHECK_FALSE(rename("R0", "First"));
  CHECK_FALSE(rename("First", "R0"));
  // Headers broken while typing: a space that leaves a taken name and a stray number, a word
  // between the name and the arrow (two declarations), text after a rule's ';' (a rule header
  // of its own); each equals a fresh analysis, and so does its undo. A rule more or less
  // renumbers the later symbols: the bodies are taken over all the same, renumbered.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"\nR15 ->", "\nR1 5 ->"}, {"\nR17 ->", "\nR17 x->"}, {"\nR18 ->", "\nR18 - >"},
           {"container(R23),\n    shape(round, power / seats);", "container(R23),\n    shape(round, power / seats);x"}}) {
    replaceFirst(text, from, to);
    CHECK(reanalyse("'" + from + "' -> '" + to + "'"));
    CHECK(program->memo->rulesTakenOver + 4 >= program->memo->rules.size());
    replaceFirst(text, to, from);
    CHECK(reanalyse("'" + to + "' -> '" + from + "'"));
    CHECK(program->memo->rulesTakenOver + 4 >= program->memo->rules.size());
  }
  CHECK(edit("0.3", "0.35", 35));
}

// More findings than the per-file cap (500): an error that cuts a long chain of calls makes every
// later rule unreachable. The findings the cap dropped are kept for the next patch.
TEST_CASE("a patch takes over the findings the per-file cap dropped", "[analysis][incremental]") {
  EditedProgram edited(generated(600));
  bool capped = false;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"Left, R41)", "Left, Leaf)"}, {"container(R41)", "container(Leaf)"}, {"R70 -> power > 0.3", "R70 -> power > 0.31"},
           {"R40 -> power", "R40 - > power"}, {"R40 - > power", "R40 -> power"}, {"container(Leaf)", "container(R41)"},
           {"R40 -> power > 0.3", "R40 -> power > 0x.3"}, {"R40 -> power > 0x.3", "R40 -> power > 0.3"}}) {
    replaceFirst(edited.text, from, to);
    CHECK(edited.reanalyse("'" + from + "' -> '" + to + "'"));
    capped = capped || !edited.program->memo->droppedFindings.empty();
  }
  CHECK(capped);
}

TEST_CASE("patched reanalyses equal fresh analyses through random edits inside bodies", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  std::string& text = buffers.files["/p/main.mcl"];
  text = generated(30);
  std::mt19937 random(seedOr(3));
  auto program = mcl::reanalyze(nullptr, "/p/main.mcl", buffers);
  std::size_t patched = 0;
  std::size_t brokenAt = std::string::npos;
  const int steps = 200;
  for (int step = 0; step < steps; ++step) {
    // A number, an alignment or the spacing of one rule, as typing inside a body changes them.
    const std::size_t rule = text.find("R" + std::to_string(random() % 30) + " ->");
    const std::size_t end = text.find(";\n", rule);
    if (brokenAt != std::string::npos) {  // the repair, in the rule broken by the last edit
      text.insert(brokenAt, ")");
      brokenAt = std::string::npos;
    } else switch (random() % 6) {
      case 5: {  // a parenthesis goes: a syntax error in the body, repaired by the next edit
        const std::size_t at = text.find(") : render(Body)", rule);
        if (at < end) {
          text.erase(at, 1);
          brokenAt = at;
        }
        break;
      }
      case 4: {  // another callee: the call graph changes (and may close a cycle)
        const std::size_t at = text.find("container(R", rule);
        if (at < end) {
          const std::size_t close = text.find(')', at);
          text.replace(at + 10, close - at - 10, "R" + std::to_string(random() % 30));
        }
        break;
      }
      case 3: {  // other names in the shape weight: uses change, every name stays used
        const char* forms[] = {"power / seats", "seats / power", "power / power"};
        for (const char* form : forms) {
          const std::size_t at = text.find(form, rule);
          if (at < end) {
            text.replace(at, std::strlen(form), forms[random() % 3]);
            break;
          }
        }
        break;
      }
      case 0: {
        const std::size_t at = text.find("> 0.", rule);
        if (at < end) text.insert(at + 4, 1, static_cast<char>('0' + random() % 10));
        break;
      }
      case 1: {
        const std::size_t at = text.find(", ", rule);
        if (at < end) text.replace(at, 2, random() % 2 ? ",  " : ",");
        break;
      }
      default: {
        for (const char* side : {"Left", "Right", "Center"}) {
          const std::size_t at = text.find(side, rule);
          if (at < end) {
            text.replace(at, std::strlen(side), random() % 2 ? "Right" : "Left");
            break;
          }
        }
      }
    }
    program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers);
    INFO("seed " << seedOr(3) << ", after edit " << step);
    REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers));
    patched += program->memo->patched;
  }
  if (!seedChosen()) CHECK(patched > steps * 3 / 4);  // as above: a property of the fixed seed's edits
}

namespace {

// Parts in memory: Body has an anchor `top` that the key `bulge` moves; Wheel has no keys, so a
// Wheel snapped to Body.top opens a gap (MCL106).
class MemoryParts final : public mcl::ModelProvider {
 public:
  std::shared_ptr<const mcl::ModelInfo> describe(const std::string& path) override {
    auto& slot = parts_[path];
    if (!slot) {
      auto info = std::make_shared<mcl::ModelInfo>();
      info->path = path;
      if (path.find("body") != std::string::npos) {
        info->shapeKeys = {"bulge"};
        mcl::AnchorInfo top;
        top.name = "top";
        top.fromColorSet = true;
        top.keysMovingRegion = {"bulge"};
        info->anchors.push_back(top);
      } else if (path.find("wheel") == std::string::npos) {
        info->status = mcl::ModelInfo::Status::NotFound;
      }
      slot = info;
    }
    return slot;
  }

 private:
  std::map<std::string, std::shared_ptr<const mcl::ModelInfo>> parts_;
};

// A program in which every check pass has findings to keep, drop or find anew.
std::string everyPassProgram(int rules) {
  std::string text = "attr float power (0, 1, 0.5);\nattr float Spare (0, 1, 0.5);\nattr int seats (2, 9, 4);\n"
                     "model Body \"parts/body\";\nmodel Wheel \"parts/wheel\";\nmodel tyre \"parts/wheel\";\nstart R0;\n";
  for (int i = 0; i < rules; ++i) {
    const std::string next = i + 1 < rules ? "R" + std::to_string(i + 1) : "Leaf";
    text += "R" + std::to_string(i) + " -> power > 0.3 ? render(Body) : container(" + next + "),\n    snap_container(Body.top, " +
            (i % 3 == 0 ? "Tyres" : next) + "), shape(bulge, power / seats);\n";
  }
  text += "Tyres -> render(Wheel) * seats;\nLeaf -> render(Wheel);\n";
  return text;
}

}  // namespace

TEST_CASE("a patch runs again exactly the passes whose facts changed, and equals a fresh analysis", "[analysis][incremental]") {
  mcl::test::MemoryLoader buffers;
  MemoryParts parts;
  mcl::AnalysisOptions options;
  options.models = &parts;
  std::string& text = buffers.files["/p/main.mcl"];
  text = everyPassProgram(12);
  auto program = mcl::reanalyze(nullptr, "/p/main.mcl", buffers, options);
  for (const char* code : {"MCL018", "MCL102", "MCL106"}) CHECK(findingsWithCode(*program, code) > 0);
  std::map<std::string, int> reruns;
  auto edit = [&](const std::string& from, const std::string& to, int near) {
    const std::size_t at = text.find(from, text.find("R" + std::to_string(near) + " ->"));
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    program = mcl::reanalyze(program.get(), "/p/main.mcl", buffers, options);
    INFO("'" << from << "' -> '" << to << "' in R" << near);
    REQUIRE_SAME_AS_FRESH(*program, *mcl::analyze("/p/main.mcl", buffers, options));
    for (const char* pass : program->memo->passesRun) ++reruns[pass];
    return program->memo->patched ? passesRun(*program) : std::string("full");
  };
  CHECK(edit("0.3", "0.35", 4).empty());
  CHECK(edit("0.35", "0.3", 4).empty());
  // A use of the wrongly cased attribute: the naming pass's fix must rename it too.
  CHECK(edit("power / seats", "Spare / seats", 5) == "unused,naming");
  CHECK(findingsWithCode(*program, "MCL103") == 0);
  CHECK(edit("Spare / seats", "power / seats", 5) == "unused,naming");
  CHECK(findingsWithCode(*program, "MCL103") == 1);
  // Another snap target: the gap check (models) and the snap order (graph) read snaps, naming
  // the uses (one rule name more or less).
  CHECK(edit("snap_container(Body.top, R8)", "snap_container(Body.top, Tyres)", 7) == "graph,models,naming");
  CHECK(edit("snap_container(Body.top, Tyres)", "snap_container(Body.top, R8)", 7) == "graph,models,naming");
  // The model that was never rendered is rendered: unused runs again (and graph, renders changed).
  CHECK(edit("render(Body)", "render(tyre)", 2) == "graph,unused,models,naming");
  CHECK(findingsWithCode(*program, "MCL102") == 0);
  CHECK(edit("render(tyre)", "render(Body)", 2) == "graph,unused,models,naming");
  // A call made unconditional changes what the graph reads (and a use of `power` goes).
  CHECK(edit("power > 0.3 ? render(Body) : container(R10)", "render(Body), container(R10)", 9) == "graph,models,naming");
  CHECK(edit("render(Body), container(R10)", "power > 0.3 ? render(Body) : container(R10)", 9) == "graph,models,naming");
  // A syntax error and its repair: the passes that read syntax facts run again, and the models
  // pass, whose snaps and calls the broken item changed.
  CHECK(edit("shape(bulge, power", "shape(bulge power", 6) == "graph,unused,models");
  CHECK(edit("shape(bulge power", "shape(bulge, power", 6) == "graph,unused,models");
  // A rule that gets a parameter is not patched (nor are its callers' calls): every pass runs
  // again, the parameters pass too, and both calls of R11 now lack the argument (MCL021).
  CHECK(edit("Leaf -> render(Wheel);", "Leaf(model part) -> render(part);", 11) == "full");
  CHECK(findingsWithCode(*program, "MCL021") == 2);
  CHECK(edit("Leaf(model part) -> render(part);", "Leaf -> render(Wheel);", 11) == "full");
  CHECK(findingsWithCode(*program, "MCL021") == 0);
  for (const auto& pass : mcl::analysisPasses())
    if (pass.name != "resolve") CHECK(reruns[pass.name] > 0);
}

// A rule that comes or goes is a patch too: symbols keep their ids, a new rule's symbol is added
// at the end of the table, and the table's last symbol (here the shape key `bulge`, used in every
// rule) takes the slot of one that went, renumbered where it is used.
TEST_CASE("rules that come and go are patched with stable symbol ids", "[analysis][incremental]") {
  MemoryParts parts;
  EditedProgram edited(everyPassProgram(12), &parts);
  const auto& program = edited.program;
  auto reanalyse = [&](const std::string& from, const std::string& to) { return edited.edit(from, to); };
  const std::size_t symbols = program->symbols.size();
  const mcl::SymbolId r5 = program->lookup(mcl::SymbolKind::Rule, "R5");
  const mcl::SymbolId bulge = program->lookup(mcl::SymbolKind::Attribute, "bulge");
  REQUIRE(bulge == symbols - 1);  // shape keys come last in a fresh analysis
  // Text after a rule's ';' is a rule header of its own: `x` is added at the end.
  CHECK(reanalyse("shape(bulge, power / seats);\nR6 ->", "shape(bulge, power / seats);x\nR6 ->"));
  CHECK(program->lookup(mcl::SymbolKind::Rule, "x") == symbols);
  CHECK(program->lookup(mcl::SymbolKind::Rule, "R5") == r5);
  CHECK(findingsWithCode(*program, "MCL001") == 1);
  CHECK(reanalyse("shape(bulge, power / seats);x\nR6 ->", "shape(bulge, power / seats);\nR6 ->"));
  CHECK(program->symbols.size() == symbols);
  // A word between a rule's name and its arrow: two rules, the first without a body.
  CHECK(reanalyse("\nR7 ->", "\nR7 y->"));
  CHECK(program->lookup(mcl::SymbolKind::Rule, "y") == symbols);
  CHECK(reanalyse("\nR7 y->", "\nR7 ->"));
  // A rename to a taken name: R5 goes (a second definition of R1 now, MCL008), calls of R5 are
  // unknown; `bulge` moves into R5's slot, renumbered in the 12 rules that use it.
  CHECK(reanalyse("\nR5 ->", "\nR1 ->"));
  CHECK(program->lookup(mcl::SymbolKind::Rule, "R5") == mcl::kNoSymbol);
  CHECK(program->lookup(mcl::SymbolKind::Attribute, "bulge") == r5);
  CHECK(findingsWithCode(*program, "MCL008") == 1);
  CHECK(findingsWithCode(*program, "MCL002") > 0);
  // Its undo: R5 comes back, at the end.
  CHECK(reanalyse("\nR1 -> power > 0.3 ? render(Body) : container(R6)", "\nR5 -> power > 0.3 ? render(Body) : container(R6)"));
  CHECK(program->lookup(mcl::SymbolKind::Rule, "R5") == symbols - 1);
  CHECK(findingsWithCode(*program, "MCL008") == 0);
  // Rules pasted and deleted, several at once.
  CHECK(reanalyse("\nR9 ->", "\nA -> render(Wheel);\nB -> container(A);\nR9 ->"));
  CHECK(reanalyse("\nA -> render(Wheel);\nB -> container(A);\nR9 ->", "\nR9 ->"));
  CHECK(reanalyse("0.3", "0.35"));
}

// The symbol that would take a removed one's slot is used in more rules than a patch renumbers:
// the whole analysis numbers the symbols anew.
TEST_CASE("a rule that goes takes the whole analysis when the last symbol is used everywhere", "[analysis][incremental]") {
  MemoryParts parts;
  EditedProgram edited(everyPassProgram(80), &parts);
  CHECK_FALSE(edited.edit("\nR5 ->", "\nR1 ->"));
  // Its undo adds a rule: patched.
  CHECK(edited.edit("\nR1 -> power > 0.3 ? render(Body) : container(R6)", "\nR5 -> power > 0.3 ? render(Body) : container(R6)"));
}
