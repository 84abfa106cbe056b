// A real editor against mcl-lsp: headless Neovim's built-in client must receive the diagnostics.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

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
