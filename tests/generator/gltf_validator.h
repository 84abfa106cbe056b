// Runs Khronos glTF-Validator (npm `gltf-validator`, pinned in validator/package-lock.json) on
// files the tests wrote. Installs it with `npm ci` on first use; without node/npm the check is
// skipped with a WARN, so the C++ tests still run on a machine without Node.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace mcl::test {

struct ValidationOutcome {
  bool skipped = false;  // node or npm unavailable
  bool passed = false;   // every file had zero errors
  std::string output;    // the validator's report (one line per file, then each error)
};

ValidationOutcome validateGltfFiles(const std::vector<std::string>& paths);

// How many files of a validation had neither errors nor warnings (their report line says so).
std::size_t countCleanFiles(const ValidationOutcome& outcome);

// A fresh folder under the build tree for the files one test writes.
std::string outputDirectory(const std::string& name);

}  // namespace mcl::test
