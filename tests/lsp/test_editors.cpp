// A real editor against mcl-lsp: headless Neovim's built-in client must receive the diagnostics.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <unistd.h>

#include "lsp_client.h"

namespace fs = std::filesystem;

TEST_CASE("headless Neovim receives mcl-lsp's diagnostics", "[lsp][editors]") {
  if (std::system("command -v nvim > /dev/null 2>&1") != 0) {
    WARN("nvim is not installed; skipping the Neovim test");
    return;
  }
  fs::path dir = fs::temp_directory_path() / ("mcl-lsp-nvim-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path file = dir / "car.mcl", out = dir / "diagnostics.txt";
  std::ofstream(file) << "start Car;\nCar -> container(Whel);\nWheel -> ;\n";
  std::string command = "cd '" + dir.string() + "' && MCL_FILE='" + file.string() + "' MCL_LSP='" MCL_LSP_BINARY
                        "' MCL_NVIM_OUT='" + out.string() +
                        "' timeout 60 nvim --headless --clean -n -i NONE -c 'luafile " MCL_SOURCE_DIR
                        "/tests/lsp/neovim_diagnostics.lua' > /dev/null 2>&1";
  int status = std::system(command.c_str());
  CHECK(status == 0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  INFO("Neovim saw: " << text.str());
  CHECK(text.str().find("1:17 MCL002") != std::string::npos);
  CHECK(text.str().find("Wheel") != std::string::npos);  // the "did you mean" of the message
  fs::remove_all(dir);
}

TEST_CASE("mcl-lsp --check runs the pipeline once and prints the findings", "[lsp][check]") {
  fs::path dir = fs::temp_directory_path() / ("mcl-lsp-check-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path file = dir / "car.mcl";
  std::ofstream(file) << "start Car;\nCar -> container(Whel);\nWheel -> ;\n";
  const mcl::test::CheckRun run = mcl::test::runCheck(file.string());
  const std::string& output = run.output;
  INFO(output);
  CHECK(run.status == 1);  // errors found
  // The gcc form every tool prints (project/render.h).
  CHECK(output.find(file.string() + ":2:18: error[MCL002]: unknown rule 'Whel'") != std::string::npos);
  CHECK(output.find("symbols") != std::string::npos);
  fs::remove_all(dir);
}
