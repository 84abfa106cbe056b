// Runs the real mcl-check binary for the end-to-end tests.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace checker_test {

struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeAll(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `mcl-check ARGS` in `cwd` (ARGS are passed to the shell as written).
inline RunResult runCheck(const std::string& args, const std::filesystem::path& cwd) {
  static int counter = 0;
  std::filesystem::path base = std::filesystem::path(MCL_CHECKER_WORK_DIR) / "io";
  std::filesystem::create_directories(base);
  std::string stem = (base / std::to_string(++counter)).string();
  // The part metadata cache lives in the test's work folder, never in the user's home.
  std::string cache = (std::filesystem::path(MCL_CHECKER_WORK_DIR) / "cache").string();
  std::string command = "cd " + quote(cwd.string()) + " && MCL_CHECK_CACHE_DIR=" + quote(cache) + " " +
                        quote(MCL_CHECK_BINARY) + " " + args + " >" +
                        quote(stem + ".out") + " 2>" + quote(stem + ".err") + " </dev/null";
  int raw = std::system(command.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readAll(stem + ".out");
  r.err = readAll(stem + ".err");
  return r;
}

inline std::filesystem::path fixtures() { return MCL_CHECKER_FIXTURES; }

// A fresh copy of fixture folder `name` that a test may change.
inline std::filesystem::path freshCopy(const std::string& name, const std::string& as) {
  std::filesystem::path target = std::filesystem::path(MCL_CHECKER_WORK_DIR) / as;
  std::filesystem::remove_all(target);
  std::filesystem::create_directories(target.parent_path());
  std::filesystem::copy(fixtures() / name, target, std::filesystem::copy_options::recursive);
  return target;
}

}  // namespace checker_test
