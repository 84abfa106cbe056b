// The language server's layering (docs/architecture.md, "The language server's layers"):
// JSON stops at the protocol layer, and the analysis-facing code knows no LSP.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = MCL_SOURCE_DIR;

std::string treePath(const fs::path& p) { return fs::relative(p, kRoot).generic_string(); }

std::vector<fs::path> sourcesUnder(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".cpp" || ext == ".h")) out.push_back(entry.path());
  }
  REQUIRE_FALSE(out.empty());  // the scan sees the sources
  return out;
}

struct Includes {
  std::vector<std::string> system;  // <...>
  std::vector<std::string> quoted;  // "..."
};

Includes includesOf(const fs::path& file) {
  static const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  Includes out;
  std::ifstream in(file);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, include)) (m[1] == "<" ? out.system : out.quoted).push_back(m[2]);
  return out;
}

bool includesJson(const Includes& includes) {
  for (const auto& s : includes.system)
    if (s.rfind("nlohmann/", 0) == 0) return true;
  return false;
}

// A quoted include as a file of the tree: mcl/<layer>/… from <layer>/include, else beside `from`.
std::optional<fs::path> resolve(const fs::path& from, const std::string& name) {
  if (name.rfind("mcl/", 0) == 0) {
    const std::string layer = name.substr(4, name.find('/', 4) - 4);
    fs::path p = kRoot / layer / "include" / name;
    if (fs::exists(p)) return p;
  }
  fs::path beside = from.parent_path() / name;
  if (fs::exists(beside)) return beside;
  return std::nullopt;  // a generated header (the ANTLR lexer) or a third-party one
}

// Every file of the tree that `file` reaches through quoted includes, itself included.
std::set<std::string> closure(const fs::path& file) {
  std::set<std::string> seen;
  std::vector<fs::path> todo{file};
  while (!todo.empty()) {
    fs::path p = todo.back();
    todo.pop_back();
    if (!seen.insert(treePath(p)).second) continue;
    for (const auto& q : includesOf(p).quoted)
      if (auto next = resolve(p, q)) todo.push_back(fs::canonical(*next));
  }
  return seen;
}

bool inProtocolLayer(const std::string& path) {
  return path.rfind("lsp/src/protocol/", 0) == 0 || path.rfind("lsp/include/mcl/lsp/protocol/", 0) == 0 ||
         path == "lsp/include/mcl/lsp/lsp_server.h";  // the entry point: the dispatcher's JSON sink
}

}  // namespace

TEST_CASE("within lsp/, only the protocol layer includes nlohmann", "[lsp][layering]") {
  std::set<std::string> withJson;
  for (const std::string folder : {"lsp/src", "lsp/include", "lsp/tools"})
    for (const auto& file : sourcesUnder(folder))
      if (includesJson(includesOf(file))) withJson.insert(treePath(file));
  CHECK(withJson.count("lsp/src/protocol/json_read.cpp") == 0);  // through json.h, not on its own
  CHECK(withJson.count("lsp/include/mcl/lsp/protocol/json.h") == 1);
  for (const auto& path : withJson) {
    INFO(path);
    CHECK(inProtocolLayer(path));
  }
  // The protocol's types and errors are plain C++, so that the typed server can use them.
  for (const char* plain : {"lsp/include/mcl/lsp/protocol/types.h", "lsp/include/mcl/lsp/protocol/errors.h"}) {
    INFO(plain);
    CHECK(withJson.count(plain) == 0);
  }
}

TEST_CASE("the typed server and the workspace reach no JSON, and the workspace no LSP types", "[lsp][layering]") {
  // The typed server: LSP types, no JSON.
  std::vector<fs::path> typed{kRoot / "lsp/include/mcl/lsp/language_server.h"};
  for (const auto& f : sourcesUnder("lsp/src/server")) typed.push_back(f);
  for (const auto& file : typed)
    for (const auto& reached : closure(fs::canonical(file))) {
      INFO(treePath(file) << " reaches " << reached);
      CHECK_FALSE(includesJson(includesOf(kRoot / reached)));
    }
  // The analysis-facing API and its implementation: neither JSON nor anything of the protocol.
  std::vector<fs::path> analysisFacing{kRoot / "lsp/include/mcl/lsp/workspace.h", kRoot / "lsp/include/mcl/lsp/preview.h",
                                       kRoot / "lsp/src/workspace.cpp", kRoot / "lsp/src/workspace_internal.h",
                                       kRoot / "lsp/src/navigation.cpp", kRoot / "lsp/src/completion.cpp"};
  for (const auto& file : analysisFacing) {
    REQUIRE(fs::exists(file));
    for (const auto& reached : closure(fs::canonical(file))) {
      INFO(treePath(file) << " reaches " << reached);
      CHECK_FALSE(includesJson(includesOf(kRoot / reached)));
      CHECK_FALSE(inProtocolLayer(reached));
      CHECK(reached != "lsp/include/mcl/lsp/language_server.h");
    }
  }
}

TEST_CASE("no LSP below lsp/: lang, project, engine and checker know nothing of the protocol", "[lsp][layering]") {
  // The engine and the checker use nlohmann for files (glTF, parts, the model cache, reports),
  // which is not the protocol: what is checked is that no library below the server reaches the
  // server's headers or speaks JSON-RPC or LSP method names.
  static const std::regex protocolWords(R"(jsonrpc|textDocument/|publishDiagnostics|mcl/preview|mcl/attributes)");
  for (const std::string folder : {"lang", "project", "engine", "checker"})
    for (const auto& file : sourcesUnder(folder)) {
      INFO(treePath(file));
      const Includes includes = includesOf(file);
      for (const auto& q : includes.quoted) CHECK(q.rfind("mcl/lsp/", 0) != 0);
      if (folder == "lang") CHECK_FALSE(includesJson(includes));  // project reads .mcl-check.json with it
      std::ifstream in(file);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      CHECK_FALSE(std::regex_search(text, protocolWords));
    }
}
