#include "mcl/checker/discovery.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "mcl/project/glob.h"
#include "mcl/lang/source.h"

namespace mcl::checker {
namespace fs = std::filesystem;
namespace {

bool skippedFolder(const fs::path& folder) {
  std::string name = folder.filename().string();
  return (name.size() > 1 && name[0] == '.') || name == "node_modules";
}

void addFolder(const fs::path& root, std::set<std::string>& out, std::vector<std::string>& errors) {
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    errors.push_back("'" + root.string() + "': " + ec.message());
    return;
  }
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) {
      errors.push_back("'" + it->path().string() + "': " + ec.message());
      break;
    }
    std::error_code typeError;
    if (it->is_directory(typeError)) {
      if (skippedFolder(it->path())) it.disable_recursion_pending();
      continue;
    }
    if (it->path().extension() == ".mcl" && it->is_regular_file(typeError))
      out.insert(normalizePath(it->path().string()));
  }
}

// The leading segments of `pattern` without glob characters: where the walk starts.
std::string globBase(const std::string& pattern) {
  std::string base;
  std::size_t start = 0;
  while (true) {
    std::size_t slash = pattern.find('/', start);
    if (slash == std::string::npos) break;
    std::string segment = pattern.substr(start, slash - start);
    if (project::hasGlobCharacters(segment)) break;
    base = pattern.substr(0, slash + 1);
    start = slash + 1;
  }
  return base;
}

std::size_t expandGlob(const std::string& pattern, std::set<std::string>& out, std::vector<std::string>& errors) {
  std::string base = globBase(pattern);
  std::string rest = pattern.substr(base.size());
  fs::path root = base.empty() ? fs::path(".") : fs::path(base);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return 0;
  std::size_t matches = 0;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::string relative = it->path().lexically_relative(root).generic_string();
    std::error_code typeError;
    bool folder = it->is_directory(typeError);
    if (folder && skippedFolder(it->path()) && !project::globMatch(rest, relative)) {
      it.disable_recursion_pending();
      continue;
    }
    if (!project::globMatch(rest, relative)) continue;
    ++matches;
    if (folder) {
      addFolder(it->path(), out, errors);
      it.disable_recursion_pending();
    } else if (it->is_regular_file(typeError)) {
      out.insert(normalizePath(it->path().string()));
    }
  }
  return matches;
}

}  // namespace

Discovery discoverFiles(const std::vector<std::string>& arguments, project::ConfigResolver& configs) {
  Discovery result;
  std::set<std::string> found;
  for (const std::string& argument : arguments) {
    std::error_code ec;
    fs::file_status status = fs::status(argument, ec);
    if (!ec && fs::is_directory(status)) {
      addFolder(argument, found, result.errors);
    } else if (!ec && fs::is_regular_file(status)) {
      found.insert(normalizePath(argument));
    } else if (!ec && fs::exists(status)) {
      result.errors.push_back("'" + argument + "': not a regular file");
    } else if (project::hasGlobCharacters(argument)) {
      if (expandGlob(argument, found, result.errors) == 0)
        result.errors.push_back("'" + argument + "': no file matches this pattern");
    } else {
      result.errors.push_back("'" + argument + "': no such file or directory");
    }
  }
  for (const std::string& file : found) {
    auto config = configs.forFile(file);
    if (config && config->ignores(file)) {
      ++result.ignoredByConfig;
      continue;
    }
    result.files.push_back(file);
  }
  return result;
}

}  // namespace mcl::checker
