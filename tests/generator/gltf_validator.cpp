#include "gltf_validator.h"

#include <sys/stat.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>

namespace mcl::test {
namespace {

std::string validatorDirectory() { return std::string(MCL_SOURCE_DIR) + "/tests/generator/validator"; }

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run(const std::string& command, std::string& output) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Installs the validator once per test process; false (with a WARN printed) when impossible.
bool ensureInstalled() {
  static std::once_flag once;
  static bool available = false;
  std::call_once(once, [] {
    std::string ignored;
    if (run("command -v node && command -v npm", ignored) != 0) {
      std::fprintf(stderr, "WARN: node/npm not found; glTF-Validator checks are skipped\n");
      return;
    }
    const std::string dir = validatorDirectory();
    if (!std::filesystem::exists(dir + "/node_modules/gltf-validator")) {
      std::string output;
      if (run("cd " + shellQuote(dir) + " && npm ci --no-audit --no-fund", output) != 0) {
        std::fprintf(stderr, "WARN: `npm ci` for glTF-Validator failed; checks are skipped\n%s\n", output.c_str());
        return;
      }
    }
    available = true;
  });
  return available;
}

}  // namespace

ValidationOutcome validateGltfFiles(const std::vector<std::string>& paths) {
  ValidationOutcome outcome;
  if (!ensureInstalled()) {
    outcome.skipped = true;
    return outcome;
  }
  std::string command = "node " + shellQuote(validatorDirectory() + "/validate.js");
  for (const auto& path : paths) command += " " + shellQuote(path);
  outcome.passed = run(command, outcome.output) == 0;
  return outcome;
}

std::string outputDirectory(const std::string& name) {
  const std::string dir = std::string(MCL_BINARY_DIR) + "/test-output/generator/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::size_t countCleanFiles(const ValidationOutcome& outcome) {
  const std::string cleanSummary = ": 0 errors, 0 warnings,";
  std::size_t clean = 0;
  for (std::size_t at = 0; (at = outcome.output.find(cleanSummary, at)) != std::string::npos; ++at) ++clean;
  return clean;
}

}  // namespace mcl::test
