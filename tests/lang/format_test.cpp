// The formatter: one canonical layout, comments kept, idempotent, and the AST unchanged —
// checked on a hand-written case and on every .mcl file in the repository.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "read_file.h"
#include "mcl/lang/format.h"
#include "mcl/lang/parser.h"

namespace fs = std::filesystem;
using namespace mcl;
using mcl::test::readFile;

TEST_CASE("the formatter gives the canonical layout and keeps comments", "[format]") {
  std::string messy =
      "// Header comment\n"
      "attr   float power(0,1) ;\n\n\n"
      "model Hood   \"parts/Hood\";\n"
      "start Car ;\n"
      "Car->power>0.7?container( 1,1 , -1*2 ,Left,CarFront ) :render(Hood)*2 , mirror(CarFront);\n"
      "/* block */\n"
      "CarFront -> render(Hood), // trailing note\n"
      "  render(Hood);\n"
      "Long -> container(1, 1, 1, Left, Front, Top, SomeVeryLongRuleName), container(1, 1, 1, Right, Back, Bottom, AnotherLongRule);\n";
  auto formatted = formatSource(messy);
  REQUIRE(formatted);
  CHECK(*formatted ==
        "// Header comment\n"
        "attr float power (0, 1);\n\n"
        "model Hood \"parts/Hood\";\n"
        "start Car;\n"
        "Car -> power > 0.7 ? container(1, 1, -1 * 2, Left, CarFront) : render(Hood) * 2, mirror(CarFront);\n"
        "/* block */\n"
        "CarFront ->\n"
        "    render(Hood), // trailing note\n"
        "    render(Hood);\n"
        "Long ->\n"
        "    container(1, 1, 1, Left, Front, Top, SomeVeryLongRuleName),\n"
        "    container(1, 1, 1, Right, Back, Bottom, AnotherLongRule);\n");
  CHECK(formatSource(*formatted) == formatted);
}

TEST_CASE("the formatter lays out the forms of MCL 1.2", "[format]") {
  std::string messy =
      "attr enum style(sedan ,coupe,wagon)=coupe ;\n"
      "Car->style==coupe?container(Doors( Cabin5,5 ,1.5,true )):rotate( 30,Fin(-0.3) ) ,rotate(0,-15,5,Fin(1))*2;\n"
      "Doors( model cabin,int doors ,float scale,bool left )->render(cabin),snap_container(cabin.front,Fin(scale));\n"
      "Fin(float size)->container(size,size,size,Bottom,Tip());\n"
      "Long(model cabin, int doors, float scale) -> container(1, 1, 1, Left, Front, Top, Doors(cabin, doors, scale, true)), "
      "rotate(90, Doors(cabin, doors, scale, false));\n";
  auto formatted = formatSource(messy);
  REQUIRE(formatted);
  CHECK(*formatted ==
        "attr enum style (sedan, coupe, wagon) = coupe;\n"
        "Car ->\n"
        "    style == coupe ? container(Doors(Cabin5, 5, 1.5, true)) : rotate(30, Fin(-0.3)),\n"
        "    rotate(0, -15, 5, Fin(1)) * 2;\n"
        "Doors(model cabin, int doors, float scale, bool left) ->\n"
        "    render(cabin),\n"
        "    snap_container(cabin.front, Fin(scale));\n"
        "Fin(float size) -> container(size, size, size, Bottom, Tip());\n"
        "Long(model cabin, int doors, float scale) ->\n"
        "    container(1, 1, 1, Left, Front, Top, Doors(cabin, doors, scale, true)),\n"
        "    rotate(90, Doors(cabin, doors, scale, false));\n");
  CHECK(formatSource(*formatted) == formatted);
}

TEST_CASE("the formatter keeps a byte order mark", "[format]") {
  CHECK(formatSource("\xEF\xBB\xBFstart   A;") == std::optional<std::string>("\xEF\xBB\xBFstart A;\n"));
}

TEST_CASE("the formatter refuses files with syntax errors", "[format]") {
  CHECK_FALSE(formatSource("A -> render(X"));
}

TEST_CASE("range formatting touches only the declarations in the range", "[format]") {
  std::string text = "A->render(X);\nB->render(Y);\nC->render(Z);\n";
  auto result = formatRange(text, {15, 16});
  REQUIRE(result);
  CHECK(text.substr(result->range.begin, result->range.size()) == "B->render(Y);");
  CHECK(result->newText == "B -> render(Y);");
}

TEST_CASE("formatting every .mcl in the repository is idempotent and keeps the AST", "[format]") {
  int checked = 0;
  fs::path root(MCL_SOURCE_DIR);
  for (const char* folder : {"examples", "tests"}) {
    if (!fs::exists(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      if (entry.path().extension() != ".mcl") continue;
      std::string text = readFile(entry.path());
      ParseResult before = parse(0, text);
      if (!before.diagnostics.empty()) continue;  // fixtures for syntax errors
      INFO(entry.path().string());
      auto once = formatSource(text);
      REQUIRE(once);
      auto twice = formatSource(*once);
      REQUIRE(twice);
      CHECK(*twice == *once);
      ParseResult after = parse(0, *once);
      CHECK(after.diagnostics.empty());
      CHECK(ast::dump(after.tree, false) == ast::dump(before.tree, false));
      ++checked;
    }
  }
  CHECK(checked > 0);
}
