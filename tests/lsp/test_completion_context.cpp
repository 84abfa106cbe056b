// Completion reads the text before the cursor with the language's lexer: it stays quiet inside
// strings and comments (closed or not), sees past them when they are closed, and replaces the
// word being typed, up to the cursor. Through the Workspace, the server's JSON-free core.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "mcl/lsp/workspace.h"

namespace {

using mcl::lsp::CompletionList;
using mcl::lsp::Workspace;

const std::string kPath = "/completion/context.mcl";
const std::string kProgram = "attr float wheel_size (0.4, 0.9, 0.6);\nstart Car;\nWheel -> shape(long, wheel_size);\n";

// Completes at the `|` of `text` (appended to a valid program), which is removed.
CompletionList completeAt(const std::string& text) {
  std::string full = kProgram + text;
  std::size_t bar = full.find('|');
  REQUIRE(bar != std::string::npos);
  full.erase(bar, 1);
  Workspace workspace;
  REQUIRE(workspace.open(kPath, full, 1).empty());
  std::uint32_t line = static_cast<std::uint32_t>(std::count(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(bar), '\n'));
  std::size_t lineStart = full.rfind('\n', bar == 0 ? 0 : bar - 1);
  lineStart = lineStart == std::string::npos || bar == 0 ? 0 : lineStart + 1;
  return workspace.complete(kPath, {line, static_cast<std::uint32_t>(bar - lineStart)});
}

bool offers(const CompletionList& list, const std::string& labelStart) {
  return std::any_of(list.items.begin(), list.items.end(),
                     [&](const auto& item) { return item.label.compare(0, labelStart.size(), labelStart) == 0; });
}

}  // namespace

TEST_CASE("completion is quiet inside strings and comments", "[lsp][completion]") {
  for (const char* text : {
           "model M \"parts/ty|re\";\n",      // inside a closed string
           "model M \"parts/ty|",             // an unterminated string at the end of the buffer
           "model M \"a\\\"b|",               // after an escaped quote, still inside
           "model M \"a\\|",                  // a backslash just before the cursor
           "Car -> render(Wheel); // rend|",  // a line comment at the end of the buffer
           "// render|\nCar -> Wheel;\n",     // a line comment that a line break ends after the cursor
           "/* ren|",                         // an unterminated block comment
           "/* a\n ren| */ Car -> Wheel;\n",  // inside a closed block comment
       }) {
    INFO(text);
    CompletionList list = completeAt(text);
    CHECK(list.items.empty());
    CHECK_FALSE(list.replace);
  }
}

TEST_CASE("completion sees past closed strings and comments", "[lsp][completion]") {
  for (const char* text : {
           "// a comment\nCar -> |",
           "/* render( */ Car -> |",
           "model M \"broken\nCar -> |",  // a line break ends an unterminated string
           "model M \"parts/tyre\"; Car -> |",
       }) {
    INFO(text);
    CompletionList list = completeAt(text);
    CHECK(offers(list, "render("));
    CHECK(offers(list, "wheel_size"));
  }
}

TEST_CASE("completion replaces the word being typed, up to the cursor", "[lsp][completion]") {
  SECTION("a partial identifier at the end of the buffer") {
    CompletionList list = completeAt("Car -> shape(long, whe|");
    REQUIRE(list.replace);
    CHECK(list.replace->start.column == std::string("Car -> shape(long, ").size());
    CHECK(list.replace->end.column == std::string("Car -> shape(long, whe").size());
    REQUIRE_FALSE(list.items.empty());
    CHECK(list.items.front().label == "wheel_size");
  }
  SECTION("a partial identifier followed by more of the word") {
    CompletionList list = completeAt("Car -> ren|der(Wheel);\n");
    REQUIRE(list.replace);
    CHECK(list.replace->start.column == std::string("Car -> ").size());
    CHECK(list.replace->end.column == std::string("Car -> ren").size());
    CHECK(offers(list, "render("));
  }
  SECTION("a keyword being typed is a word too") {
    CompletionList list = completeAt("Car -> wheel_size > 0.5 ? rend|");
    REQUIRE(list.replace);
    CHECK(list.replace->start.column == std::string("Car -> wheel_size > 0.5 ? ").size());
    CHECK(offers(list, "render("));
  }
  SECTION("after `Rule.` nothing but anchors of a model, and `parent.` its fields") {
    CompletionList list = completeAt("Car -> container(parent.|");
    CHECK(offers(list, "width"));
    CHECK_FALSE(offers(list, "render("));
  }
}
