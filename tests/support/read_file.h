// Whole-file reading for tests.
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mcl::test {

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace mcl::test
