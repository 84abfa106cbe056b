// No tool includes another tool's headers: what they share lives in lang/ or project/.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The mcl/<folder>/ headers the C++ files under `folder` (of the source tree) include.
std::vector<std::string> includedHeaders(const std::string& folder) {
  static const std::regex include(R"(^\s*#\s*include\s*[<"](mcl/[a-z_]+/[^>"]+)[>"])");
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
  requireOnly("capi", {"lang", "project", "engine"});  // the C API: a layer above the libraries, like a tool
}

TEST_CASE("no tool's build links another tool's library", "[project][layering]") {
  auto text = [](const std::string& file) {
    std::ifstream in(fs::path(MCL_SOURCE_DIR) / file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  CHECK(text("engine/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("engine/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  CHECK(text("lsp/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("checker/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  CHECK(text("project/CMakeLists.txt").find("mcl_engine") == std::string::npos);
  CHECK(text("project/CMakeLists.txt").find("mcl_checker") == std::string::npos);
  CHECK(text("project/CMakeLists.txt").find("mcl_lsp") == std::string::npos);
  // Nothing below the C API links it (only its tests and benchmarks do).
  static const std::regex capi(R"(\bmcl_c\b)");
  for (const char* file : {"lang/CMakeLists.txt", "project/CMakeLists.txt", "engine/CMakeLists.txt",
                           "checker/CMakeLists.txt", "lsp/CMakeLists.txt"}) {
    INFO(file);
    CHECK_FALSE(std::regex_search(text(file), capi));
  }
}
