// mcl-fmt as CI uses it: --check fails on an unformatted file and names it, formatting rewrites
// it, and afterwards --check passes; files with syntax errors are left alone.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Run {
  int status;
  std::string out;
};

Run run(const std::string& arguments) {
  std::string command = std::string(MCL_FMT_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

TEST_CASE("mcl-fmt --check, formatting in place, and refusal on syntax errors", "[fmt]") {
  fs::path dir = fs::temp_directory_path() / ("mcl-fmt-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path messy = dir / "messy.mcl";
  fs::path broken = dir / "broken.mcl";
  std::ofstream(messy) << "start A;\nA->render(M)*2 ,container(B);\nB -> ;\nmodel M \"m\";\n";
  std::ofstream(broken) << "start A;\nA -> render(M;\n";

  Run check = run("--check " + messy.string());
  CHECK(check.status == 1);
  CHECK(check.out.find("messy.mcl") != std::string::npos);

  Run diff = run("--diff " + messy.string());
  CHECK(diff.status == 1);
  CHECK(diff.out.find("+A -> render(M) * 2, container(B);") != std::string::npos);
  CHECK(read(messy).find("A->render") != std::string::npos);  // --diff wrote nothing

  CHECK(run(messy.string()).status == 0);
  CHECK(read(messy) == "start A;\nA -> render(M) * 2, container(B);\nB -> ;\nmodel M \"m\";\n");
  CHECK(run("--check " + messy.string()).status == 0);

  std::string before = read(broken);
  Run refused = run(broken.string());
  CHECK(refused.status == 1);
  CHECK(refused.out.find("syntax errors") != std::string::npos);
  CHECK(read(broken) == before);

  CHECK(run("--check " + (dir / "missing.mcl").string()).status == 2);
  fs::remove_all(dir);
}
