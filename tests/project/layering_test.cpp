// The layering invariants of docs/architecture.md: dependencies point only downwards (lang ←
// project ← engine, checker ← tools; lsp above), no tool includes another tool's headers (what
// they share lives in lang/ or project/), lang/ uses no library but the ANTLR runtime, and the
// ANTLR-generated parser is built once into the build tree and never committed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// "path: header" for every header that the C++ files under `folder` (of the source tree)
// include and `include` (its first group the header) matches.
std::vector<std::string> includesMatching(const std::string& folder, const std::regex& include) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(MCL_SOURCE_DIR) / folder)) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file() || (extension != ".cpp" && extension != ".h")) continue;
    std::ifstream in(entry.path());
    std::string line;
    std::smatch match;
    while (std::getline(in, line))
      if (std::regex_search(line, match, include))
        found.push_back(fs::relative(entry.path(), MCL_SOURCE_DIR).string() + ": " + match[1].str());
  }
  return found;
}

// The mcl/<folder>/ headers the C++ files under `folder` include.
std::vector<std::string> includedHeaders(const std::string& folder) {
  static const std::regex include(R"(^\s*#\s*include\s*[<"](mcl/[a-z_]+/[^>"]+)[>"])");
  return includesMatching(folder, include);
}

std::string fileText(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every file of the source tree outside build folders, version control and installed packages.
std::vector<fs::path> sourceTreeFiles() {
  std::vector<fs::path> files;
  const fs::path root(MCL_SOURCE_DIR);
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && it.depth() == 0 && name.rfind("build", 0) == 0) {
      it.disable_recursion_pending();
    } else if (it->is_directory() && (name == ".git" || name == "node_modules")) {
      it.disable_recursion_pending();
    } else if (it->is_regular_file()) {
      files.push_back(fs::relative(it->path(), root));
    }
  }
  return files;
}

void requireOnly(const std::string& folder, const std::vector<std::string>& allowed) {
  const auto headers = includedHeaders(folder);
  REQUIRE_FALSE(headers.empty());  // the scan sees the sources
  for (const std::string& header : headers) {
    const std::string name = header.substr(header.find(": ") + 2);
    const std::string layer = name.substr(4, name.find('/', 4) - 4);
    INFO(header);
    CHECK(std::find(allowed.begin(), allowed.end(), layer) != allowed.end());
  }
}

}  // namespace

TEST_CASE("no tool includes another tool's headers; libraries include only the layers below", "[project][layering]") {
  requireOnly("lang", {"lang"});
  requireOnly("project", {"lang", "project"});
  requireOnly("engine/src", {"lang", "engine"});
  requireOnly("engine/include", {"lang", "engine"});
  requireOnly("engine/tools", {"lang", "project", "engine"});  // mcl-gen, mcl-part
  requireOnly("checker", {"lang", "project", "engine", "checker"});
  requireOnly("lsp/src", {"lang", "project", "lsp"});
  requireOnly("lsp/include", {"lang", "project", "lsp"});
  requireOnly("lsp/tools", {"lang", "project", "engine", "lsp"});
  requireOnly("python", {"lang", "project", "engine"});  // the Python module stands where mcl-gen stands
  requireOnly("capi", {"lang", "project", "engine"});  // the C API: a layer above the libraries, like a tool
}

TEST_CASE("no tool's build links another tool's library", "[project][layering]") {
  auto text = [](const std::string& file) { return fileText(fs::path(MCL_SOURCE_DIR) / file); };
  CHECK(text("engine/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("engine/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  CHECK(text("lsp/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("checker/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  CHECK(text("project/CMakeLists.txt").find("mcl_engine") == std::string::npos);
  CHECK(text("project/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("project/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  CHECK(text("python/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("python/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  // Nothing below the C API links it (only its tests and benchmarks do).
  static const std::regex capi(R"(\bmcl_c\b)");
  for (const char* file : {"lang/CMakeLists.txt", "project/CMakeLists.txt", "engine/CMakeLists.txt",
                           "checker/CMakeLists.txt", "lsp/CMakeLists.txt"}) {
    INFO(file);
    CHECK_FALSE(std::regex_search(text(file), capi));
  }
}

TEST_CASE("lang uses no library but the ANTLR runtime; no public header includes a JSON or XML library",
          "[project][layering]") {
  // Formats other than MCL (parts, JSON configuration, the protocol) are read above lang/.
  static const std::regex foreign(R"(^\s*#\s*include\s*[<"]((nlohmann|tinyxml2|glm|CLI)[/.][^>"]*)[>"])");
  for (const std::string& use : includesMatching("lang", foreign)) FAIL_CHECK(use);
  const std::string langBuild = fileText(fs::path(MCL_SOURCE_DIR) / "lang/CMakeLists.txt");
  for (const char* library : {"nlohmann", "tinyxml2", "glm", "mcl_project", "mcl_engine"}) {
    INFO(library);
    CHECK(langBuild.find(library) == std::string::npos);
  }
  // A tool that includes a library's headers gets their JSON or XML parser only if it asks.
  static const std::regex parser(R"(^\s*#\s*include\s*[<"]((nlohmann|tinyxml2)[/.][^>"]*)[>"])");
  for (const char* headers : {"lang/include", "project/include", "engine/include"})
    for (const std::string& use : includesMatching(headers, parser)) FAIL_CHECK(use);
}

TEST_CASE("the ANTLR-generated parser is built once, in the build tree, and never committed", "[project][layering]") {
  std::vector<std::string> runsAntlr, compilesParser;
  for (const fs::path& file : sourceTreeFiles()) {
    const std::string name = file.filename().string();
    const std::string extension = file.extension().string();
    const fs::path path = fs::path(MCL_SOURCE_DIR) / file;
    // What the ANTLR tool writes: the lexer and parser, their token and interpreter files.
    if (name.rfind("MCLLexer", 0) == 0 || name.rfind("MCLParser", 0) == 0 || extension == ".interp" ||
        extension == ".tokens")
      FAIL_CHECK("generated by ANTLR: " << file.string());
    if ((extension == ".cpp" || extension == ".h") && fileText(path).rfind("// Generated from", 0) == 0)
      FAIL_CHECK("generated by ANTLR: " << file.string());
    if (name == "CMakeLists.txt" || extension == ".cmake") {
      const std::string text = fileText(path);
      if (text.find("COMMAND ${ANTLR4_TOOL}") != std::string::npos) runsAntlr.push_back(file.string());
      if (text.find("MCLParser.cpp") != std::string::npos) compilesParser.push_back(file.string());
    }
  }
  CHECK(runsAntlr == std::vector<std::string>{"lang/CMakeLists.txt"});
  CHECK(compilesParser == std::vector<std::string>{"lang/CMakeLists.txt"});
  // Into the build tree, as one object library that mcl_lang links.
  const std::string langBuild = fileText(fs::path(MCL_SOURCE_DIR) / "lang/CMakeLists.txt");
  CHECK(langBuild.find("set(MCL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/") != std::string::npos);
  CHECK(langBuild.find("add_library(mcl_grammar OBJECT ${MCL_GEN_SOURCES})") != std::string::npos);
  CHECK(langBuild.find("$<TARGET_OBJECTS:mcl_grammar>") != std::string::npos);
}
