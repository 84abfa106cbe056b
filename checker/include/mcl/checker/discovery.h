// Turns command-line arguments (files, folders, globs) into the sorted list of rule files to check.
#pragma once
#include <string>
#include <vector>

#include "mcl/project/config.h"

namespace mcl::checker {

struct Discovery {
  std::vector<std::string> files;   // absolute, normalised, sorted, unique
  std::vector<std::string> errors;  // "'x.mcl': no such file or directory" and the like
  std::size_t ignoredByConfig = 0;  // files left out by an "ignore" glob
};

// A file is taken as named, whatever its extension. A folder contributes every `*.mcl` below
// it (hidden folders such as .git and folders named node_modules are skipped; symbolic links to
// folders are not followed). A glob (`*`, `?`, `[...]`, `**`) is expanded relative to the current
// folder; a glob that matches nothing is an error. Files matching an "ignore" glob of their
// configuration are left out.
Discovery discoverFiles(const std::vector<std::string>& arguments, project::ConfigResolver& configs);

}  // namespace mcl::checker
