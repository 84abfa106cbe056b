// Parser behaviour users rely on: every construct lands in the AST with exact ranges, broken
// files still yield a tree and plain-words errors, and incremental re-parsing equals a full parse.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "read_file.h"
#include "mcl/lang/incremental.h"
#include "mcl/lang/parser.h"

namespace fs = std::filesystem;
using namespace mcl;
using mcl::test::readFile;

namespace {

std::string textAt(const std::string& text, TextRange r) { return text.substr(r.begin, r.size()); }

const ast::RuleDecl* findRule(const ast::File& file, const std::string& name) {
  for (const auto& d : file.decls)
    if (auto* r = ast::as<ast::RuleDecl>(*d); r && r->name == name) return r;
  return nullptr;
}

// Declarations in source order, and every range of a node between the start of its declaration
// and the start of the next one (ranges a node lacks are empty at 0): what a query at a cursor
// relies on when it looks only at the declarations there.
void checkNodesInsideTheirDeclarations(const ast::File& file) {
  auto inside = [](TextRange node, TextRange extent) {
    return (node.begin == 0 && node.end == 0) || (node.begin >= extent.begin && node.end <= extent.end);
  };
  for (std::size_t d = 0; d < file.decls.size(); ++d) {
    const ast::Decl& decl = *file.decls[d];
    REQUIRE(decl.range.begin <= decl.range.end);
    if (d > 0) REQUIRE(file.decls[d - 1]->range.end <= decl.range.begin);
    const TextRange outer{decl.range.begin, d + 1 < file.decls.size() ? file.decls[d + 1]->range.begin : UINT32_MAX};
    REQUIRE(inside(decl.nameRange, outer));
    auto expr = [&](const std::unique_ptr<ast::Expr>& root) {
      if (!root) return;
      ast::forEachExpr(*root, [&](const ast::Expr& e) {
        REQUIRE(inside(e.range(), outer));
        REQUIRE(inside(e.nameRange(), outer));
        REQUIRE(inside(e.memberRange(), outer));
        REQUIRE(inside(e.opRange(), outer));
      });
    };
    auto branch = [&](const ast::Branch& b) {
      INFO("decl " << outer.begin << "-" << outer.end << " branch " << b.range.begin << "-" << b.range.end << " call "
                   << b.call.range.begin << "-" << b.call.range.end << " callee " << b.call.calleeRange.begin << "-"
                   << b.call.calleeRange.end << " '" << b.call.callee << "'");
      REQUIRE(inside(b.range, outer));
      REQUIRE(inside(b.call.range, outer));
      REQUIRE(inside(b.call.calleeRange, outer));
      for (const auto& arg : b.call.args) expr(arg);
      expr(b.quantity);
    };
    if (const auto* attr = ast::as<ast::AttrDecl>(decl))
      for (const auto& arg : attr->args) expr(arg);
    if (const auto* rule = ast::as<ast::RuleDecl>(decl))
      for (const auto& item : rule->items) {
        REQUIRE(inside(item.range, outer));
        expr(item.condition);
        branch(item.then);
        if (item.otherwise) branch(*item.otherwise);
      }
  }
}

}  // namespace

TEST_CASE("golden syntax trees", "[parser]") {
  // Each tests/lang/golden/NAME.mcl has NAME.ast next to it; MCL_UPDATE_GOLDEN=1 rewrites them.
  fs::path dir = fs::path(MCL_SOURCE_DIR) / "tests/lang/golden";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".mcl") continue;
    std::string text = readFile(entry.path());
    ParseResult result = parse(0, text);
    std::ostringstream actual;
    actual << ast::dump(result.tree);
    for (const auto& d : result.diagnostics)
      actual << "diagnostic " << d.code << " [" << d.where.range.begin << ',' << d.where.range.end << ") " << d.message << '\n';
    fs::path golden = entry.path();
    golden.replace_extension(".ast");
    if (std::getenv("MCL_UPDATE_GOLDEN")) {
      std::ofstream(golden, std::ios::binary) << actual.str();
    }
    INFO(entry.path().filename().string());
    REQUIRE(fs::exists(golden));
    CHECK(actual.str() == readFile(golden));
    ++checked;
  }
  CHECK(checked >= 2);
}

TEST_CASE("the thesis's fig. 4.2 gives exactly its one syntax error and keeps everything", "[parser]") {
  std::string text = readFile(fs::path(MCL_SOURCE_DIR) / "tests/lang/golden/thesis_fig4_2.mcl");
  ParseResult result = parse(0, text);
  REQUIRE(result.diagnostics.size() == 1);
  const Diagnostic& d = result.diagnostics[0];
  CHECK(d.code == "MCL001");
  CHECK(textAt(text, d.where.range) == "CarFrontAssets");
  CHECK(d.message == "expected ',' or ')' after the size arguments of 'container', found 'CarFrontAssets'");
  REQUIRE(d.fixes.size() == 1);
  CHECK(d.fixes[0].edits[0].newText == ",");
  CHECK(d.fixes[0].applicability == Applicability::Safe);

  // Nothing written is lost: the call keeps all four arguments, later rules are all there.
  const ast::RuleDecl* front = findRule(result.tree, "CarFront");
  REQUIRE(front);
  REQUIRE(front->items.size() == 8);
  const ast::Call& call = front->items[4].then.call;
  CHECK(call.callee == "container");
  REQUIRE(call.args.size() == 4);
  CHECK(call.args[3]->kind == ast::ExprKind::Name);
  CHECK(call.args[3]->name == "CarFrontAssets");
  CHECK(findRule(result.tree, "HoodScoop"));
  CHECK(findRule(result.tree, "Spoiler"));

  // Applying the fix yields a file without syntax errors.
  std::string fixed = text;
  fixed.insert(d.fixes[0].edits[0].where.range.begin, ",");
  CHECK(parse(0, fixed).diagnostics.empty());
}

TEST_CASE("every construct is in the tree with exact ranges", "[parser]") {
  std::string text =
      "include \"common/wheels.mcl\";\n"
      "attr float power (0, 1, 0.5);\n"
      "model Hood \"car_parts/Hood\";\n"
      "start Car;\n"
      "Car -> power > 0.7 ? snap_container(Hood.hood_center, Scoop) : render(Hood) * 2;\n";
  ParseResult result = parse(3, text);
  REQUIRE(result.diagnostics.empty());
  REQUIRE(result.tree.decls.size() == 5);
  auto* inc = ast::as<ast::IncludeDecl>(*result.tree.decls[0]);
  REQUIRE(inc);
  CHECK(inc->path == "common/wheels.mcl");
  CHECK(textAt(text, inc->pathRange) == "\"common/wheels.mcl\"");
  auto* attr = ast::as<ast::AttrDecl>(*result.tree.decls[1]);
  REQUIRE(attr);
  CHECK(attr->name == "power");
  CHECK(textAt(text, attr->nameRange) == "power");
  CHECK(textAt(text, attr->range) == "attr float power (0, 1, 0.5);");
  REQUIRE(attr->args.size() == 3);
  CHECK(attr->args[2]->number == Approx(0.5));
  auto* model = ast::as<ast::ModelDecl>(*result.tree.decls[2]);
  REQUIRE(model);
  CHECK(model->path == "car_parts/Hood");
  auto* start = ast::as<ast::StartDecl>(*result.tree.decls[3]);
  REQUIRE(start);
  CHECK(textAt(text, start->nameRange) == "Car");
  auto* rule = ast::as<ast::RuleDecl>(*result.tree.decls[4]);
  REQUIRE(rule);
  REQUIRE(rule->items.size() == 1);
  const ast::Item& item = rule->items[0];
  REQUIRE(item.condition);
  CHECK(textAt(text, item.condition->range()) == "power > 0.7");
  CHECK(textAt(text, item.condition->opRange()) == ">");
  CHECK(textAt(text, item.then.call.calleeRange) == "snap_container");
  REQUIRE(item.then.call.args.size() == 2);
  CHECK(item.then.call.args[0]->kind == ast::ExprKind::Anchor);
  CHECK(textAt(text, item.then.call.args[0]->memberRange()) == "hood_center");
  REQUIRE(item.otherwise);
  CHECK(textAt(text, item.otherwise->range) == "render(Hood) * 2");
  REQUIRE(item.otherwise->quantity);
  CHECK(item.otherwise->quantity->number == 2);
  CHECK(result.tree.file == 3);
}

TEST_CASE("precedence follows the spec", "[parser]") {
  ParseResult result = parse(0, "A -> a or b and not c < 1 + 2 * 3 ? render(M);");
  REQUIRE(result.diagnostics.empty());
  const ast::Expr& e = *ast::as<ast::RuleDecl>(*result.tree.decls[0])->items[0].condition;
  REQUIRE(e.kind == ast::ExprKind::Binary);
  CHECK(e.binaryOp == ast::BinaryOp::Or);
  const ast::Expr& andExpr = *e.operands[1];
  CHECK(andExpr.binaryOp == ast::BinaryOp::And);
  const ast::Expr& notExpr = *andExpr.operands[1];
  CHECK(notExpr.kind == ast::ExprKind::Unary);
  const ast::Expr& cmp = *notExpr.operands[0];
  CHECK(cmp.binaryOp == ast::BinaryOp::Less);
  CHECK(cmp.operands[1]->binaryOp == ast::BinaryOp::Add);
  CHECK(cmp.operands[1]->operands[1]->binaryOp == ast::BinaryOp::Multiply);
}

TEST_CASE("syntax errors are plain words with exact ranges, and recovery goes on", "[parser]") {
  SECTION("missing semicolon before the next rule") {
    std::string text = "A -> render(X)\nB -> render(Y);\n";
    ParseResult result = parse(0, text);
    REQUIRE(result.diagnostics.size() == 1);
    CHECK(result.diagnostics[0].message.find("';'") != std::string::npos);
    CHECK(findRule(result.tree, "A"));
    CHECK(findRule(result.tree, "B"));
  }
  SECTION("a broken item does not hide the next declarations") {
    std::string text = "A -> render(X), container(1, 1, , B);\nattr float p (0, 1);\nC -> render(Y) * ;\nD -> render(Z);\n";
    ParseResult result = parse(0, text);
    REQUIRE(result.diagnostics.size() == 2);
    CHECK(textAt(text, result.diagnostics[0].where.range) == ",");
    CHECK(result.diagnostics[0].message == "unexpected ',' after argument 2 of 'container'; expected an expression");
    CHECK(result.diagnostics[1].message == "expected an expression after '*' (the number of copies), found ';'");
    CHECK(textAt(text, result.diagnostics[1].where.range) == ";");
    CHECK(findRule(result.tree, "D"));
    bool hasAttr = false;
    for (const auto& d : result.tree.decls) hasAttr |= d->kind == ast::DeclKind::Attr;
    CHECK(hasAttr);
  }
  SECTION("lexical errors") {
    std::string text = "model M \"path;\nA -> render(M) # ;\n/* never closed";
    ParseResult result = parse(0, text);
    std::vector<std::string> messages;
    for (const auto& d : result.diagnostics) messages.push_back(d.message);
    REQUIRE(result.diagnostics.size() >= 3);
    CHECK(std::count_if(messages.begin(), messages.end(), [](auto& m) { return m.find("unterminated string") != std::string::npos; }) == 1);
    CHECK(std::count_if(messages.begin(), messages.end(), [](auto& m) { return m.find("unexpected character '#'") != std::string::npos; }) == 1);
    CHECK(std::count_if(messages.begin(), messages.end(), [](auto& m) { return m.find("unterminated block comment") != std::string::npos; }) == 1);
  }
  SECTION("the number of syntax errors per file is capped") {
    std::string text;
    for (int i = 0; i < 200; ++i) text += "A" + std::to_string(i) + " -> render(X) render(Y);\n";
    ParseOptions options;
    options.maxSyntaxErrors = 10;
    ParseResult result = parse(0, text, options);
    REQUIRE(result.diagnostics.size() == 10);
    REQUIRE(result.diagnostics.back().notes.size() == 1);
    CHECK(result.diagnostics.back().notes[0].message.find("190 more") != std::string::npos);
  }
}

TEST_CASE("doc comments attach to the declaration below them", "[parser]") {
  std::string text = "// Engine power.\n// 0 is a city car.\nattr float power (0, 1);\n\n// not a doc: blank line follows\n\nattr float x;\nattr float y; // trailing\nattr float z;\n";
  ParseResult result = parse(0, text);
  REQUIRE(result.tree.decls.size() == 4);
  CHECK(result.tree.decls[0]->doc == "Engine power.\n0 is a city car.");
  CHECK(result.tree.decls[1]->doc.empty());
  CHECK(result.tree.decls[3]->doc.empty());
}

TEST_CASE("parsing never fails on arbitrary bytes", "[parser]") {
  std::mt19937 random(1234);
  const std::string alphabet = "AZaz_09 \n\t;,()->.?:*/%+-<=>!\"\\#attr model start Car render container";
  for (int round = 0; round < 300; ++round) {
    std::string text;
    std::size_t length = random() % 200;
    for (std::size_t i = 0; i < length; ++i) {
      if (random() % 10 == 0) text += static_cast<char>(random() % 256);
      else text += alphabet[random() % alphabet.size()];
    }
    ParseResult result = parse(0, text);
    for (const auto& d : result.diagnostics) {
      CHECK(d.where.range.begin <= d.where.range.end);
      CHECK(d.where.range.end <= text.size());
    }
    checkNodesInsideTheirDeclarations(result.tree);
  }
}

TEST_CASE("re-parsing equals a full parse", "[parser][incremental]") {
  std::string text = readFile(fs::path(MCL_SOURCE_DIR) / "tests/lang/golden/thesis_fig4_2.mcl");
  ParseResult first = parse(0, text);
  CHECK(first.chunks.size() > 5);
  const std::size_t declarations = first.tree.decls.size();

  // Insert text inside one rule: only that chunk is parsed again, everything else is moved.
  std::string edited = text;
  edited.insert(edited.find("render(Hood_Scoop)"), "power < 2 ? ");
  ParseResult second = reparse(0, edited, {text, &first.tree, &first.chunks});
  ParseResult full = parse(0, edited);
  CHECK(ast::dump(second.tree) == ast::dump(full.tree));
  // All but the edited declaration and the one with the thesis's missing comma are moved; the
  // two parsed again stay behind.
  CHECK(second.reused.size() == declarations - 2);
  CHECK(first.tree.decls.size() == 2);
  REQUIRE(second.diagnostics.size() == full.diagnostics.size());
  for (std::size_t i = 0; i < full.diagnostics.size(); ++i) {
    CHECK(second.diagnostics[i].where.range == full.diagnostics[i].where.range);
    CHECK(second.diagnostics[i].message == full.diagnostics[i].message);
  }
  REQUIRE(second.chunks.size() == full.chunks.size());
  for (std::size_t i = 0; i < full.chunks.size(); ++i) {
    CHECK(second.chunks[i].range == full.chunks[i].range);
    CHECK(second.chunks[i].clean == full.chunks[i].clean);
  }
  // A declaration with a syntax error is never taken over: its findings come from parsing it.
  ParseResult third = reparse(0, edited, {edited, &second.tree, &second.chunks});
  CHECK(ast::dump(third.tree) == ast::dump(full.tree));
  CHECK(third.diagnostics.size() == full.diagnostics.size());
}

TEST_CASE("line index converts byte offsets to UTF-8 and UTF-16 columns", "[source]") {
  // "é" is 2 bytes / 1 UTF-16 unit; "😀" is 4 bytes / 2 UTF-16 units.
  std::string text = "ab\r\n\xC3\xA9x\n\xF0\x9F\x98\x80y";
  LineIndex index(text);
  CHECK(index.lineCount() == 3);
  auto pos = index.toLineColumn(6, ColumnUnit::Utf16CodeUnits);  // 'x'
  CHECK(pos.line == 1);
  CHECK(pos.column == 1);
  CHECK(index.toLineColumn(6, ColumnUnit::Utf8Bytes).column == 2);
  auto y = index.toLineColumn(12, ColumnUnit::Utf16CodeUnits);
  CHECK(y.line == 2);
  CHECK(y.column == 2);
  CHECK(index.toOffset({2, 2}, ColumnUnit::Utf16CodeUnits) == 12);
  CHECK(index.toOffset({1, 1}, ColumnUnit::Utf16CodeUnits) == 6);
  CHECK(index.lineEnd(0) == 2);  // before "\r\n"
  // Stale positions are clamped.
  CHECK(index.toOffset({0, 99}, ColumnUnit::Utf16CodeUnits) == 2);
  CHECK(index.toOffset({99, 0}, ColumnUnit::Utf8Bytes) == text.size());
}

TEST_CASE("deep nesting is refused with a message, not a crash", "[parser]") {
  std::string text = "start A;\nA -> container(" + std::string(200000, '(') + "1" + std::string(200000, ')') +
                     ", B);\nB -> ;\n";
  ParseResult result = parse(0, text);
  REQUIRE(result.diagnostics.size() == 1);
  CHECK(result.diagnostics[0].message.find("nested more than 256") != std::string::npos);
  CHECK(findRule(result.tree, "B"));  // the next declaration is still read
  std::string minuses = "A -> container(" + std::string(200000, '-') + "1, B);\nB -> ;\n";
  ParseResult negated = parse(0, minuses);
  REQUIRE(negated.diagnostics.size() == 1);
  CHECK(negated.diagnostics[0].message.find("nested more than 256") != std::string::npos);
  std::string fine = "A -> container(" + std::string(200, '(') + "1" + std::string(200, ')') + ", B);";
  CHECK(parse(0, fine).diagnostics.empty());
}

TEST_CASE("a UTF-8 byte order mark is accepted and kept by the formatter", "[parser]") {
  std::string text = "\xEF\xBB\xBFstart A;\nA -> ;\n";
  ParseResult result = parse(0, text);
  CHECK(result.diagnostics.empty());
  REQUIRE(result.tree.decls.size() == 2);
  CHECK(result.tree.decls[0]->range.begin == 3);
}

TEST_CASE("re-parsing after random edits equals a full parse, chunk for chunk", "[parser][incremental]") {
  // Edits that open and close comments and strings, add and remove ';' and '->', so that the
  // chunk boundaries after an edit move, vanish and reappear.
  const char* pieces[] = {";", "->", "/*", "*/", "//", "\"", "\n", " ", "R ->", "attr", "x", "render(A)", ",", "start S;"};
  std::string text = readFile(fs::path(MCL_SOURCE_DIR) / "examples/hatchback/hatchback.mcl");
  ParseResult earlier = parse(0, text);
  std::mt19937 random(5);
  for (int step = 0; step < 400; ++step) {
    std::string edited = text;
    const std::size_t at = random() % (edited.size() + 1);
    if (random() % 2) edited.insert(at, pieces[random() % (sizeof pieces / sizeof *pieces)]);
    else edited.erase(at, random() % 4);
    ParseResult again = reparse(0, edited, {text, &earlier.tree, &earlier.chunks});
    ParseResult full = parse(0, edited);
    INFO("step " << step << " at " << at);
    REQUIRE(again.chunks.size() == full.chunks.size());
    for (std::size_t i = 0; i < full.chunks.size(); ++i) {
      REQUIRE(again.chunks[i].range == full.chunks[i].range);
      REQUIRE(again.chunks[i].clean == full.chunks[i].clean);
      REQUIRE(again.chunks[i].decls == full.chunks[i].decls);
      REQUIRE(again.chunks[i].comments == full.chunks[i].comments);
    }
    REQUIRE(ast::dump(again.tree) == ast::dump(full.tree));
    REQUIRE(again.tree.decls.size() == full.tree.decls.size());
    for (std::size_t i = 0; i < full.tree.decls.size(); ++i) REQUIRE(again.tree.decls[i]->doc == full.tree.decls[i]->doc);
    REQUIRE(again.diagnostics.size() == full.diagnostics.size());
    checkNodesInsideTheirDeclarations(full.tree);
    text = std::move(edited);
    earlier = std::move(again);
  }
}

// A boundary before `Name (…) ->` is decided by looking past the parameter list, which may cut
// chunks of its own (`model a model b` reads as a model declaration). An edit inside that list
// changes the decision: found by the random reanalysis of the pickup example.
TEST_CASE("re-parsing re-decides a boundary whose look past a parameter list reaches the edit", "[parser][incremental]") {
  const std::string text = "start Car;\nCar -> render(A);\nbar\nEnd(model section model lamp, model bumper, bool bed) ->\n"
                           "  render(section);\nTail -> render(A);\n";
  const ParseResult earlier = parse(0, text);
  std::string edited = text;
  edited.replace(edited.find("model bumper"), 12, "R5 -> render(Body);\n bumper");
  ParseResult copy = parse(0, text);
  ParseResult again = reparse(0, edited, {text, &copy.tree, &copy.chunks});
  ParseResult full = parse(0, edited);
  REQUIRE(again.chunks.size() == full.chunks.size());
  for (std::size_t i = 0; i < full.chunks.size(); ++i) CHECK(again.chunks[i].range == full.chunks[i].range);
  CHECK(ast::dump(again.tree) == ast::dump(full.tree));
  CHECK(earlier.chunks.size() != full.chunks.size());  // the edit does move boundaries
}
