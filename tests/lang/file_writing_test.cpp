// writeFileAtomically: the one way every tool writes a file (fixed rule files, reports, formatted
// files, generated vehicles).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "mcl/lang/source.h"

namespace {

std::string freshDirectory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mcl-lang-tests-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string contentOf(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

mode_t modeOf(const std::string& path) {
  struct stat s {};
  REQUIRE(::stat(path.c_str(), &s) == 0);
  return s.st_mode & 07777;
}

int filesIn(const std::string& dir) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  return files;
}

}  // namespace

TEST_CASE("a file is replaced whole and no temporary is left behind", "[lang][files]") {
  const std::string dir = freshDirectory("replace");
  std::string error;
  for (bool durable : {true, false}) {
    REQUIRE(mcl::writeFileAtomically(dir + "/a.glb", "first", error, durable));
    REQUIRE(mcl::writeFileAtomically(dir + "/a.glb", "second", error, durable));
    CHECK(contentOf(dir + "/a.glb") == "second");
    CHECK(filesIn(dir) == 1);
  }
  REQUIRE(mcl::writeFileAtomically(dir + "/empty.mcl", "", error));
  CHECK(contentOf(dir + "/empty.mcl").empty());
}

TEST_CASE("a new file gets the usual permissions, a rewritten one keeps its own", "[lang][files]") {
  const std::string dir = freshDirectory("modes");
  const mode_t mask = ::umask(022);  // this test alone sets it; restored below
  std::string error;
  REQUIRE(mcl::writeFileAtomically(dir + "/new.json", "{}", error));
  CHECK(modeOf(dir + "/new.json") == 0644);  // not mkstemp's 0600: others can read a report

  REQUIRE(::chmod((dir + "/new.json").c_str(), 0600) == 0);
  REQUIRE(mcl::writeFileAtomically(dir + "/new.json", "{\"again\": true}", error));
  CHECK(modeOf(dir + "/new.json") == 0600);
  REQUIRE(::chmod((dir + "/new.json").c_str(), 0755) == 0);
  REQUIRE(mcl::writeFileAtomically(dir + "/new.json", "{}", error, /*durable=*/false));
  CHECK(modeOf(dir + "/new.json") == 0755);
  ::umask(mask);
}

TEST_CASE("a file that cannot be written is reported and nothing is left", "[lang][files]") {
  const std::string dir = freshDirectory("failure");
  std::string error;
  CHECK_FALSE(mcl::writeFileAtomically(dir + "/missing/folder/a.glb", "x", error));
  CHECK(error.find("missing/folder/a.glb") != std::string::npos);

  // The target is a folder: the temporary is written, the rename fails, the temporary goes.
  std::filesystem::create_directories(dir + "/taken/inside");
  error.clear();
  CHECK_FALSE(mcl::writeFileAtomically(dir + "/taken", "x", error));
  CHECK(error.find("cannot replace") != std::string::npos);
  CHECK(filesIn(dir) == 0);
  CHECK(std::filesystem::is_directory(dir + "/taken/inside"));
}
