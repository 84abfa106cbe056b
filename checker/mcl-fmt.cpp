// mcl-fmt: rewrites rule files in the canonical layout (lang/include/mcl/lang/format.h).
//   mcl-fmt FILE|FOLDER|GLOB...     format in place (atomically)
//   mcl-fmt --check ...             change nothing; list files that are not formatted, exit 1
//   mcl-fmt --diff ...              print what would change as a unified diff
//   mcl-fmt -                       read standard input, write the result to standard output
// Exit status: 0 all formatted (or formatted now), 1 --check/--diff found unformatted files or a
// file has syntax errors, 2 usage or I/O problems.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <iterator>

#include "mcl/checker/check.h"
#include "mcl/project/config.h"
#include "mcl/checker/discovery.h"
#include "mcl/checker/report.h"
#include "mcl/lang/format.h"
#include "mcl/lang/source.h"

int main(int argc, char** argv) {
  CLI::App app{"mcl-fmt: formats MCL rule files in the one canonical layout"};
  std::vector<std::string> inputs;
  bool checkOnly = false, diff = false;
  unsigned width = 100;
  app.add_option("inputs", inputs, "files, folders (every *.mcl below) or globs; '-' reads standard input")->required();
  app.add_flag("--check", checkOnly, "change nothing; list the files that are not formatted and exit 1");
  app.add_flag("--diff", diff, "change nothing; print a unified diff of what would change");
  app.add_option("--line-length", width, "longest rule kept on one line (default 100)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  mcl::FormatOptions options;
  options.maxLineLength = width;

  if (inputs.size() == 1 && inputs[0] == "-") {
    std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    auto formatted = mcl::formatSource(text, options);
    if (!formatted) {
      std::cerr << "<stdin>: not formatted: the text has syntax errors (mcl-check shows them)\n";
      return 1;
    }
    std::cout << *formatted;
    return 0;
  }

  mcl::project::ConfigResolver configs;
  mcl::checker::Discovery found = mcl::checker::discoverFiles(inputs, configs);
  for (const auto& error : found.errors) std::cerr << "mcl-fmt: " << error << "\n";
  if (!found.errors.empty()) return 2;

  int status = 0;
  for (const auto& path : found.files) {
    auto text = mcl::project::readFile(path);
    std::string shown = mcl::project::displayPath(path, std::filesystem::current_path().string());
    if (!text) {
      std::cerr << shown << ": cannot be read\n";
      status = 2;
      continue;
    }
    auto formatted = mcl::formatSource(*text, options);
    if (!formatted) {
      std::cerr << shown << ": not formatted: the file has syntax errors (mcl-check shows them)\n";
      status = std::max(status, 1);
      continue;
    }
    if (*formatted == *text) continue;
    if (checkOnly) {
      std::cout << shown << "\n";
      status = std::max(status, 1);
    } else if (diff) {
      std::cout << mcl::checker::unifiedDiff(shown, *text, *formatted);
      status = std::max(status, 1);
    } else {
      std::string error;
      if (!mcl::writeFileAtomically(path, *formatted, error)) {
        std::cerr << shown << ": " << error << "\n";
        status = 2;
      }
    }
  }
  return status;
}
