// The semantic model's API: what checker/, engine/ and lsp/ read from a Program.
#include <algorithm>
#include <chrono>
#include <random>
#include <set>
#include <thread>

#include <catch2/catch.hpp>

#include "fixture_support.h"
#include "mcl/lang/analysis.h"

namespace {

struct Analysed {
  mcl::test::MemoryLoader loader;
  mcl::test::JsonModelProvider models;
  std::unique_ptr<mcl::Program> program;
};

// Analyses `text` as /mem/main.mcl, with extra files in `more` (path → text); paths may also
// reach `allowedRoots`.
std::unique_ptr<Analysed> analyseText(const std::string& text, std::map<std::string, std::string> more = {},
                                      bool withModels = false, std::vector<std::string> allowedRoots = {}) {
  auto a = std::make_unique<Analysed>();
  a->loader.files["/mem/main.mcl"] = text;
  for (auto& [path, content] : more) a->loader.files[path] = content;
  mcl::AnalysisOptions options;
  if (withModels) options.models = &a->models;
  options.paths.allowedRoots = std::move(allowedRoots);
  a->program = mcl::analyze("/mem/main.mcl", a->loader, options);
  return a;
}

std::vector<std::string> codes(const mcl::Program& program) {
  std::vector<std::string> out;
  for (const auto& d : program.diagnostics) out.push_back(d.code);
  return out;
}

std::uint32_t offsetOf(const mcl::Program& program, const std::string& needle, std::size_t nth = 1) {
  std::size_t at = std::string::npos;
  for (std::size_t i = 0; i < nth; ++i) at = program.file(0).text.find(needle, at == std::string::npos ? 0 : at + 1);
  REQUIRE(at != std::string::npos);
  return static_cast<std::uint32_t>(at);
}

const mcl::ast::RuleDecl& rule(const mcl::Program& program, const std::string& name) {
  const auto id = program.lookup(mcl::SymbolKind::Rule, name);
  REQUIRE(id != mcl::kNoSymbol);
  return static_cast<const mcl::ast::RuleDecl&>(*program.symbol(id)->decl);
}

const char* kCar =
    "attr float power (0, 1, 0.25);\n"
    "model Hood \"parts/Hood\";\n"
    "start Car;\n"
    "Car -> render(Hood), power > 0.5 ? container(1, 1, 0.5, Right, Top, Front, Body) * 2 : mirror(Body);\n"
    "Body -> snap_container(Hood.hood_center, Body2), shape(hood_length, power);\n"
    "Body2 -> render(Hood);\n";

}  // namespace

TEST_CASE("symbols: declared, built-in and model attributes, models, rules", "[analysis]") {
  auto a = analyseText(kCar);
  const auto& p = *a->program;
  CHECK(codes(p).empty());
  const auto width = p.lookup(mcl::SymbolKind::Attribute, "width");
  REQUIRE(width != mcl::kNoSymbol);
  CHECK(p.symbol(width)->origin == mcl::AttrOrigin::BuiltIn);
  CHECK(p.symbol(width)->defaultValue == Approx(1.8));
  CHECK(p.symbol(p.lookup(mcl::SymbolKind::Attribute, "length"))->defaultValue == Approx(4.2));
  const auto power = p.lookup(mcl::SymbolKind::Attribute, "power");
  REQUIRE(power != mcl::kNoSymbol);
  CHECK(p.symbol(power)->hasRange);
  CHECK(p.symbol(power)->min == 0);
  CHECK(p.symbol(power)->max == 1);
  CHECK(p.symbol(power)->defaultValue == Approx(0.25));
  CHECK(p.symbol(power)->uses.size() == 2);
  const auto hood = p.lookup(mcl::SymbolKind::Model, "Hood");
  REQUIRE(hood != mcl::kNoSymbol);
  CHECK(p.symbol(hood)->resolvedPath == "/mem/parts/Hood.dae");
  CHECK(p.symbol(hood)->info == nullptr);  // no provider
  CHECK(p.symbol(hood)->uses.size() == 3);
  CHECK(p.start == p.lookup(mcl::SymbolKind::Rule, "Car"));
  REQUIRE(p.startDecl);
  CHECK(p.startDecl->rule == p.start);
  // Models and rules live in separate name spaces: a rule may share its model's name.
  CHECK(p.lookup(mcl::SymbolKind::Rule, "Hood") == mcl::kNoSymbol);
  // Without a provider nothing knows shape keys: shape(hood_length, ...) is accepted unchecked.
  CHECK(p.lookup(mcl::SymbolKind::Attribute, "hood_length") == mcl::kNoSymbol);
}

TEST_CASE("resolution fills the syntax tree: overloads, rules, models, anchors, alignments, roles", "[analysis]") {
  auto a = analyseText(kCar);
  const auto& p = *a->program;
  const auto& car = rule(p, "Car");
  REQUIRE(car.items.size() == 2);
  const auto& render = car.items[0].then.call;
  REQUIRE(render.overload);
  CHECK(render.overload->function == mcl::BuiltinFunction::Render);
  CHECK(render.model == p.lookup(mcl::SymbolKind::Model, "Hood"));
  const auto& container = car.items[1].then.call;
  REQUIRE(container.overload);
  CHECK(container.overload->label() == "container(sx, sy, sz, align1, align2, align3, rule)");
  CHECK(container.rule == p.lookup(mcl::SymbolKind::Rule, "Body"));
  CHECK(container.align[0] == -1);  // Right
  CHECK(container.align[1] == 1);   // Top
  CHECK(container.align[2] == 1);   // Front
  CHECK(container.firstAlignArg == 3);
  CHECK(container.alignCount == 3);
  REQUIRE(car.items[1].otherwise);
  CHECK(car.items[1].otherwise->call.overload->function == mcl::BuiltinFunction::Mirror);
  const auto& condition = *car.items[1].condition;
  REQUIRE(condition.operands.size() == 2);
  CHECK(condition.operands[0]->role == mcl::ast::VariableRole::Attribute);
  CHECK(condition.operands[0]->symbol == p.lookup(mcl::SymbolKind::Attribute, "power"));

  const auto& body = rule(p, "Body");
  const auto& snap = body.items[0].then.call;
  CHECK(snap.model == p.lookup(mcl::SymbolKind::Model, "Hood"));
  CHECK(snap.anchor == "hood_center");
  CHECK(snap.rule == p.lookup(mcl::SymbolKind::Rule, "Body2"));
  const auto& shape = body.items[1].then.call;
  CHECK(shape.args[0]->role == mcl::ast::VariableRole::ShapeKeyName);

  // The call graph and reachability.
  const auto carId = p.lookup(mcl::SymbolKind::Rule, "Car");
  REQUIRE(p.callsOf.size() == p.symbols.size());
  CHECK(p.callsOf[carId].size() == 3);  // render, container, mirror
  CHECK(p.callsOf[carId][1].item == &car.items[1]);
  CHECK(p.reachable[p.lookup(mcl::SymbolKind::Rule, "Body2")]);
}

TEST_CASE("index and count resolve inside quantified calls only", "[analysis]") {
  auto a = analyseText(
      "model M \"m\";\nstart Car;\n"
      "Car -> container(1, 1, 1 / count, Slot) * 4, container(index, 1, 1, Slot);\nSlot -> render(M);\n");
  const auto& p = *a->program;
  CHECK(codes(p) == std::vector<std::string>{"MCL004"});
  const auto& car = rule(p, "Car");
  const auto& countExpr = *car.items[0].then.call.args[2]->operands[1];
  CHECK(countExpr.role == mcl::ast::VariableRole::Count);
  CHECK(car.items[1].then.call.args[0]->role == mcl::ast::VariableRole::Unresolved);
}

TEST_CASE("symbolAt and anchorAt find names under the cursor, also just after them", "[analysis]") {
  auto a = analyseText(kCar);
  const auto& p = *a->program;
  const auto bodyUse = offsetOf(p, "Body)");
  auto hit = p.symbolAt(0, bodyUse + 2);
  REQUIRE(hit);
  CHECK(hit->symbol == p.lookup(mcl::SymbolKind::Rule, "Body"));
  CHECK_FALSE(hit->isDefinition);
  CHECK(hit->where.range == mcl::TextRange{bodyUse, bodyUse + 4});
  auto after = p.symbolAt(0, bodyUse + 4);
  REQUIRE(after);
  CHECK(after->symbol == hit->symbol);
  const auto definition = offsetOf(p, "Body ->");
  auto def = p.symbolAt(0, definition);
  REQUIRE(def);
  CHECK(def->isDefinition);
  CHECK_FALSE(p.symbolAt(0, offsetOf(p, "->")));
  auto startHit = p.symbolAt(0, offsetOf(p, "Car;"));
  REQUIRE(startHit);
  CHECK(startHit->symbol == p.start);

  const auto anchor = offsetOf(p, "hood_center");
  auto anchorHit = p.anchorAt(0, anchor + 3);
  REQUIRE(anchorHit);
  CHECK(anchorHit->anchor == "hood_center");
  CHECK(anchorHit->model == p.lookup(mcl::SymbolKind::Model, "Hood"));
  CHECK(anchorHit->where.range == mcl::TextRange{anchor, anchor + 11});
  CHECK_FALSE(p.anchorAt(0, offsetOf(p, "Body2 ->")));
  CHECK_FALSE(p.symbolAt(7, 0));
}

TEST_CASE("symbolAt finds every definition and use of a program too large to sort by comparison", "[analysis]") {
  // 3 000 rules give more than 12 000 names: the position index sorts them by counting.
  std::string text = "attr float power (0, 1, 0.5);\nmodel Body \"parts/Hood\";\nstart R0;\n";
  for (int i = 0; i < 3000; ++i)
    text += "R" + std::to_string(i) + " -> power > 0.5 ? render(Body) : container(" +
            (i + 1 < 3000 ? "R" + std::to_string(i + 1) : std::string("Leaf")) + ");\n";
  text += "Leaf -> render(Body);\n";
  auto a = analyseText(text);
  const auto& p = *a->program;
  std::size_t names = 0;
  for (mcl::SymbolId id = 0; id < p.symbols.size(); ++id) {
    const auto& s = p.symbols[id];
    if (s.definition.file == 0) {
      auto hit = p.symbolAt(0, s.definition.range.begin);
      REQUIRE(hit);
      CHECK((hit->symbol == id && hit->isDefinition));
      ++names;
    }
    for (const auto& use : s.uses) {
      auto hit = p.symbolAt(0, use.range.begin + 1);
      REQUIRE(hit);
      CHECK((hit->symbol == id && !hit->isDefinition && hit->where == use));
      ++names;
    }
  }
  CHECK(names > 12000);
  CHECK_FALSE(p.symbolAt(0, offsetOf(p, " -> power") + 2));
}

TEST_CASE("includes come through the loader, in the order first reached, each once", "[analysis]") {
  auto a = analyseText("include \"lib/a.mcl\";\ninclude \"b.mcl\";\nstart Car;\nCar -> container(A), container(B);\n",
                       {{"/mem/lib/a.mcl", "include \"../b.mcl\";\nmodel M \"m\";\nA -> render(M);\n"},
                        {"/mem/b.mcl", "B -> render(M);\n"}});
  const auto& p = *a->program;
  CHECK(codes(p).empty());
  REQUIRE(p.files.size() == 3);
  CHECK(p.file(1).path == "/mem/lib/a.mcl");
  CHECK(p.file(2).path == "/mem/b.mcl");
  CHECK(p.trees.size() == 3);
  CHECK(p.findFile("/mem/lib/../b.mcl") == std::optional<mcl::FileId>(2));
  CHECK_FALSE(p.findFile("/mem/none.mcl"));
  // The model declared in a.mcl resolves its path against a.mcl's folder.
  CHECK(p.symbol(p.lookup(mcl::SymbolKind::Model, "M"))->resolvedPath == "/mem/lib/m.dae");
  const auto b = p.lookup(mcl::SymbolKind::Rule, "B");
  CHECK(p.symbol(b)->definition.file == 2);
}

TEST_CASE("an include cycle names the chain; a missing root is reported, not thrown", "[analysis]") {
  auto a = analyseText("include \"x.mcl\";\nstart Car;\nCar -> ;\n",
                       {{"/mem/x.mcl", "include \"y.mcl\";\n"}, {"/mem/y.mcl", "include \"main.mcl\";\n"}});
  const auto& p = *a->program;
  const auto found = codes(p);
  REQUIRE(std::count(found.begin(), found.end(), "MCL016") == 1);
  const auto& cycle = *std::find_if(p.diagnostics.begin(), p.diagnostics.end(),
                                    [](const mcl::Diagnostic& d) { return d.code == "MCL016"; });
  CHECK(cycle.where.file == 2);
  CHECK(cycle.notes.size() == 2);

  mcl::test::MemoryLoader empty;
  auto missing = mcl::analyze("/mem/none.mcl", empty);
  REQUIRE(!missing->diagnostics.empty());
  CHECK(missing->diagnostics.size() == 1);
  CHECK(missing->diagnostics[0].code == "MCL016");
  CHECK(missing->hasErrors());
  CHECK(missing->lookup(mcl::SymbolKind::Attribute, "width") != mcl::kNoSymbol);
  CHECK(missing->callsOf.size() == missing->symbols.size());
  CHECK(missing->reachable.size() == missing->symbols.size());
}

TEST_CASE("model-aware checks run only with a provider, which is asked once per part", "[analysis]") {
  const std::string text = "model Hood \"" MCL_SOURCE_DIR "/tests/lang/fixtures/models/Hood\";\nstart Car;\n"
                           "Car -> render(Hood), snap_container(Hood.nope, Car2), container(1, 1, hood_length, Car2);\n"
                           "Car2 -> render(Hood);\n";
  // The absolute path is allowed because its folder is an allowed root (else MCL019).
  const std::vector<std::string> fixtures{MCL_SOURCE_DIR "/tests/lang/fixtures"};
  auto without = analyseText(text, {}, false, fixtures);
  CHECK(codes(*without->program) == std::vector<std::string>{"MCL004"});  // hood_length unknown without parts
  auto with = analyseText(text, {}, true, fixtures);
  CHECK(codes(*with->program) == std::vector<std::string>{"MCL012"});
  CHECK(with->models.describeCalls == 1);
  const auto key = with->program->lookup(mcl::SymbolKind::Attribute, "hood_length");
  REQUIRE(key != mcl::kNoSymbol);
  CHECK(with->program->symbol(key)->origin == mcl::AttrOrigin::ShapeKey);
  CHECK(with->program->symbol(key)->max == 1);
}

TEST_CASE("unknown names get a safe fix when one candidate is close, and the fix removes the error",
          "[analysis][fixes]") {
  auto a = analyseText("model Hood \"h\";\nstart Car;\nCar -> container(Bdy);\nBody -> render(Hood);\n");
  const auto& p = *a->program;
  // Whether Body is reachable is unknown until the name is fixed: the error alone is reported.
  REQUIRE(codes(p) == std::vector<std::string>{"MCL002"});
  const auto& d = p.diagnostics[0];
  CHECK(d.where.range == mcl::TextRange{offsetOf(p, "Bdy"), offsetOf(p, "Bdy") + 3});
  REQUIRE(d.fixes.size() == 1);
  CHECK(d.fixes[0].applicability == mcl::Applicability::Safe);
  std::string fixed = p.file(0).text;
  const auto& edit = d.fixes[0].edits.at(0);
  fixed.replace(edit.where.range.begin, edit.where.range.size(), edit.newText);
  auto again = analyseText(fixed);
  CHECK(codes(*again->program).empty());
}

TEST_CASE("a snap through a model parameter is reported at the argument, with a note at the snap", "[analysis]") {
  const std::string dir = MCL_SOURCE_DIR "/tests/lang/fixtures/models/";
  const std::string text = "model Tire \"" + dir + "Tire\";\nmodel Hood \"" + dir + "Hood\";\nstart Car;\n"
                           "Car -> render(Hood), container(Other);\nOther -> container(Snap(Tire));\n"
                           "Snap(model part) -> snap_container(part.hub, Plain);\nPlain -> render(Hood);\n";
  auto a = analyseText(text, {}, true, {MCL_SOURCE_DIR "/tests/lang/fixtures"});
  const auto& p = *a->program;
  REQUIRE(codes(p) == std::vector<std::string>{"MCL108"});
  const auto& d = p.diagnostics[0];
  const std::uint32_t passed = offsetOf(p, "Snap(Tire)") + 5;
  CHECK(d.where.range == mcl::TextRange{passed, passed + 4});
  REQUIRE(d.notes.size() == 1);
  const std::uint32_t use = offsetOf(p, "part.hub");
  CHECK(d.notes[0].where.range == mcl::TextRange{use, use + 8});
  CHECK(d.notes[0].message == "the snap is here, as part.hub");
}

TEST_CASE("a parameter never used gets the safe fix that names it unused on purpose", "[analysis][fixes]") {
  const std::string text =
      "model Hood \"h\";\nstart Car;\nCar -> container(Part(Hood, 1, 2));\n"
      "Part(model part, float size, float _other) -> render(part);\n";
  auto a = analyseText(text);
  const auto& p = *a->program;
  REQUIRE(codes(p) == std::vector<std::string>{"MCL113"});
  const auto& d = p.diagnostics[0];
  REQUIRE(d.fixes.size() == 1);
  CHECK(d.fixes[0].applicability == mcl::Applicability::Safe);
  REQUIRE(d.fixes[0].edits.size() == 1);
  std::string fixed = text;
  const auto& edit = d.fixes[0].edits[0];
  fixed.replace(edit.where.range.begin, edit.where.range.size(), edit.newText);
  CHECK(fixed.find("Part(model part, float _size, float _other)") != std::string::npos);
  CHECK(codes(*analyseText(fixed)->program).empty());

  // `_size` taken by another parameter: renaming would clash (MCL023), so no fix.
  auto clash = analyseText("start Car;\nCar -> container(Part(1, 2));\nPart(float size, float _size) -> ;\n");
  bool found = false;
  for (const auto& f : clash->program->diagnostics)
    if (f.code == "MCL113") {
      found = true;
      CHECK(f.fixes.empty());
    }
  CHECK(found);
}

TEST_CASE("findings are capped per file and sorted", "[analysis]") {
  std::string text = "start Car;\nCar -> ";
  for (int i = 0; i < 40; ++i) text += std::string(i ? ", " : "") + "container(Missing" + std::to_string(i) + ")";
  text += ";\n";
  mcl::test::MemoryLoader loader;
  loader.files["/mem/main.mcl"] = text;
  mcl::AnalysisOptions options;
  options.maxDiagnosticsPerFile = 10;
  auto p = mcl::analyze("/mem/main.mcl", loader, options);
  REQUIRE(p->diagnostics.size() == 10);
  CHECK(std::is_sorted(p->diagnostics.begin(), p->diagnostics.end(), [](const mcl::Diagnostic& x, const mcl::Diagnostic& y) {
    return x.where.range.begin < y.where.range.begin;
  }));
  CHECK(p->diagnostics.back().notes.back().message.find("more findings") != std::string::npos);
}

TEST_CASE("no input crashes or hangs the analysis", "[analysis][robustness]") {
  // Every prefix of a program that uses every construct, and random mutations of it.
  const std::string text = std::string(kCar) +
                           "include \"x.mcl\";\nattr bool b (true);\nattr int n (0, 3);\n"
                           "X -> b ? container(Left, X) * n : shape(k, 1 / n), container(Loop);\nLoop -> container(Loop);\n";
  for (std::size_t cut = 0; cut <= text.size(); cut += 3) {
    auto a = analyseText(text.substr(0, cut));
    CHECK(a->program->files.size() >= 1);
  }
  std::mt19937 random(42);
  const std::string alphabet = "()*,;.?:-+/<>=!\"A a0 _\n";
  for (int round = 0; round < 200; ++round) {
    std::string mutated = text;
    for (int k = 0; k < 5; ++k) mutated[random() % mutated.size()] = alphabet[random() % alphabet.size()];
    auto a = analyseText(mutated);
    CHECK(a->program->files.size() >= 1);
  }
}

TEST_CASE("the same input gives the same findings", "[analysis]") {
  const std::string text = "start A;\nA -> container(B), container(C), render(M);\nB -> ;\n";
  auto first = analyseText(text);
  auto second = analyseText(text);
  REQUIRE(first->program->diagnostics.size() == second->program->diagnostics.size());
  for (std::size_t i = 0; i < first->program->diagnostics.size(); ++i) {
    CHECK(first->program->diagnostics[i].code == second->program->diagnostics[i].code);
    CHECK(first->program->diagnostics[i].message == second->program->diagnostics[i].message);
  }
}

TEST_CASE("nearestNames ranks case-only and close names first and ignores far ones", "[analysis][names]") {
  const std::vector<std::string> names = {"CarFront", "carfront", "Cabin", "CarBack", "Wheel"};
  auto near = mcl::nearestNames("Carfront", names);
  REQUIRE(near.size() >= 2);
  CHECK(near[0] == "CarFront");
  CHECK(near[1] == "carfront");
  CHECK(std::find(near.begin(), near.end(), "Wheel") == near.end());
  CHECK(mcl::nearestNames("Whele", names) == std::vector<std::string>{"Wheel"});
  CHECK(mcl::nearestNames("Xyz", names).empty());
  CHECK(mcl::nearestNames("Cabin", names, 1).empty());  // an exact match is no suggestion
}

TEST_CASE("the signature table and the diagnostic helpers", "[analysis][builtins]") {
  CHECK(mcl::overloadsOf("container").size() == 8);
  CHECK(mcl::overloadsOf("snap_container").size() == 2);
  CHECK(mcl::overloadsOf("nothing").empty());
  CHECK(mcl::isBuiltinCallee("mirror"));
  CHECK_FALSE(mcl::isBuiltinCallee("min"));
  CHECK(mcl::findMathFunction("lerp")->params.size() == 3);
  CHECK(mcl::findAlignment("Left")->side == 1);
  CHECK(mcl::findAlignment("Center")->axis == -1);
  CHECK(mcl::overloadsOf("shape")[0]->label() == "shape(key, weight)");
  CHECK(std::string(mcl::severityName(mcl::Severity::Warning)) == "warning");
  std::vector<mcl::Diagnostic> ds(3);
  ds[0].where = {1, {5, 6}};
  ds[1].where = {0, {9, 9}};
  ds[2].where = {0, {9, 9}};
  ds[1].code = "MCL101";
  ds[2].code = "MCL002";
  mcl::sortDiagnostics(ds);
  CHECK(ds[0].code == "MCL002");
  CHECK(ds[1].code == "MCL101");
  CHECK(ds[2].where.file == 1);
}

TEST_CASE("a very deeply nested expression is one error, not a stack overflow", "[analysis][robustness]") {
  auto program = [](std::size_t terms) {
    std::string sum = "1";
    for (std::size_t i = 1; i < terms; ++i) sum += " + 1";
    return "model M \"m\";\nstart Car;\nCar -> container(" + sum + ", 1, 1, B);\nB -> render(M);\n";
  };
  auto shallow = analyseText(program(100));
  CHECK(codes(*shallow->program).empty());
  auto deep = analyseText(program(100000));
  REQUIRE(codes(*deep->program) == std::vector<std::string>{"MCL001"});
  CHECK(deep->program->diagnostics[0].message.find("nested more than") != std::string::npos);
  CHECK(deep->program->hasErrors());
}

TEST_CASE("parts are described on several threads, when there is enough to read, with the findings of one", "[analysis][models]") {
  // Records which threads asked, and takes a moment per part, as reading a file does.
  class SlowProvider final : public mcl::ModelProvider {
   public:
    explicit SlowProvider(std::uint64_t bytesPerPart = kUnknownBytes) : bytesPerPart_(bytesPerPart) {}
    std::uint64_t bytesToRead(const std::string&) override { return bytesPerPart_; }
    std::shared_ptr<const mcl::ModelInfo> describe(const std::string& path) override {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      auto info = std::make_shared<mcl::ModelInfo>();
      info->path = path;
      info->status = path.find("missing") != std::string::npos ? mcl::ModelInfo::Status::NotFound : mcl::ModelInfo::Status::Ok;
      if (info->status == mcl::ModelInfo::Status::Ok) info->anchors.push_back({"top", true, {0, 1, 0}, {}});
      std::lock_guard<std::mutex> lock(mutex);
      threads.insert(std::this_thread::get_id());
      ++calls[path];
      return info;
    }
    std::mutex mutex;
    std::set<std::thread::id> threads;
    std::map<std::string, int> calls;

   private:
    std::uint64_t bytesPerPart_;
  };
  std::string text = "start Car;\nCar -> ";
  std::string models;
  for (int i = 0; i < 12; ++i) {
    const std::string name = "M" + std::to_string(i), file = i == 7 ? "missing7" : "part" + std::to_string(i);
    models += "model " + name + " \"" + file + "\";\n";
    text += std::string(i ? ", " : "") + "render(" + name + "), snap_container(" + name + (i == 3 ? ".bottom" : ".top") + ", Leaf)";
  }
  text = models + text + ";\nLeaf -> render(M0);\n";
  auto run = [&](unsigned threads, SlowProvider& provider) {
    mcl::test::MemoryLoader loader;
    loader.files["/mem/main.mcl"] = text;
    mcl::AnalysisOptions options;
    options.models = &provider;
    options.modelThreads = threads;
    return mcl::analyze("/mem/main.mcl", loader, options);
  };
  SlowProvider one, four;
  auto sequential = run(1, one);
  auto parallel = run(4, four);
  CHECK(one.threads.size() == 1);
  CHECK(four.threads.size() > 1);
  CHECK(four.calls.size() == 12);
  for (const auto& [path, calls] : four.calls) CHECK(calls == 1);
  // Parts that add up to less than a thread is worth are read on the calling thread alone;
  // enough bytes to read start the threads again.
  SlowProvider small(100 << 10), large(mcl::kBytesWorthAThread / 8);
  run(4, small);
  run(4, large);
  CHECK(small.threads.size() == 1);
  CHECK(small.calls.size() == 12);
  CHECK(large.threads.size() > 1);
  // One missing part (MCL010) and one unknown anchor (MCL012), found the same way by both.
  const std::vector<std::string> found = codes(*parallel);
  CHECK(found == codes(*sequential));
  CHECK(std::count(found.begin(), found.end(), "MCL010") == 1);
  CHECK(std::count(found.begin(), found.end(), "MCL012") == 1);
  for (std::size_t i = 0; i < parallel->symbols.size(); ++i)
    if (parallel->symbols[i].kind == mcl::SymbolKind::Model) {
      REQUIRE(parallel->symbols[i].info);
      CHECK(parallel->symbols[i].info->path == parallel->symbols[i].resolvedPath);
    }
}
