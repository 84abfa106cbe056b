#include "mcl/lang/path_policy.h"

#include <sys/stat.h>

#include <algorithm>
#include <climits>
#include <cstdlib>

#include "mcl/lang/source.h"

namespace mcl {
namespace {

bool entryExists(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0;
}

// `path` with every symbolic link resolved. For a file that does not exist (an unsaved editor
// buffer, a file about to be created), its nearest existing folder is resolved and the rest kept.
std::string resolveSymbolicLinks(const std::string& path) {
  std::string head = path, tail;
  for (;;) {
    char buffer[PATH_MAX];
    if (::realpath(head.c_str(), buffer)) return normalizePath(std::string(buffer) + tail);
    if (head.empty() || head == "/") return path;
    const auto slash = head.rfind('/');
    if (slash == std::string::npos) return path;
    tail = head.substr(slash) + tail;
    head = slash == 0 ? "/" : head.substr(0, slash);
  }
}

void addUnique(std::vector<std::string>& folders, const std::string& folder) {
  if (std::find(folders.begin(), folders.end(), folder) == folders.end()) folders.push_back(folder);
}

bool insideAny(const std::vector<std::string>& folders, const std::string& path) {
  return std::any_of(folders.begin(), folders.end(),
                     [&](const std::string& folder) { return isInsideFolder(path, folder); });
}

}  // namespace

bool isInsideFolder(const std::string& path, const std::string& folder) {
  if (folder == "/") return !path.empty() && path[0] == '/';
  return path.size() >= folder.size() && path.compare(0, folder.size(), folder) == 0 &&
         (path.size() == folder.size() || path[folder.size()] == '/');
}

std::string workspaceRootOf(const std::string& entryFile) {
  const std::string own = directoryOf(normalizePath(entryFile));
  std::string outermostConfig;
  for (std::string folder = own;; folder = directoryOf(folder)) {
    const std::string prefix = folder == "/" ? "" : folder;
    if (entryExists(prefix + "/.git")) return folder;
    if (entryExists(prefix + "/.mcl-check.json")) outermostConfig = folder;
    if (folder == "/" || folder == ".") break;
  }
  return outermostConfig.empty() ? own : outermostConfig;
}

PathConfinement::PathConfinement(const PathPolicy& policy, const std::string& entryFile) : confine_(policy.confine) {
  if (!confine_) return;  // no file-system look-ups at all
  const std::string entry = normalizePath(entryFile);
  addUnique(roots_, directoryOf(entry));
  workspaceRoot_ = workspaceRootOf(entry);
  addUnique(roots_, workspaceRoot_);
  for (const auto& root : policy.allowedRoots) {
    if (root.empty()) continue;
    addUnique(roots_, normalizePath(root));
    addUnique(explicitRoots_, normalizePath(root));
  }
  for (const auto& root : roots_) realRoots_.push_back(realPathOf(root));
}

std::string PathConfinement::refusal(const std::string& fromFile, const std::string& written,
                                     const std::string& resolved) const {
  if (!confine_) return {};
  const std::string ownFolder = directoryOf(fromFile);
  if (!written.empty() && written[0] == '/') {
    if (!insideAny(explicitRoots_, resolved))
      return "an absolute path reaches outside the workspace; name the file relative to the rule file, or allow "
             "its folder (\"allowedRoots\" in .mcl-check.json, --allow-root)";
  } else if (!isInsideFolder(resolved, ownFolder) && !insideAny(roots_, resolved)) {
    return "it leads to '" + resolved + "', outside the rule file's folder and the workspace '" + workspaceRoot_ + "'";
  }
  // Inside by its spelling; a symbolic link on the way must not lead out.
  const std::string real = realPathOf(resolved);
  if (real != resolved && !insideAny(realRoots_, real) && !isInsideFolder(real, realPathOf(ownFolder)))
    return "a symbolic link on the way leads to '" + real + "', outside the rule file's folder and the workspace";
  return {};
}

std::string PathConfinement::realPathOf(const std::string& path) const {
  const std::string folder = directoryOf(path);
  struct stat info {};
  // The last component is a link itself, or there is no folder to resolve apart: all at once.
  if (folder == "." || folder == path || (::lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode)))
    return resolveSymbolicLinks(path);
  std::string realFolder;
  {
    std::lock_guard<std::mutex> lock(realFoldersMutex_);
    auto it = realFolders_.find(folder);
    if (it == realFolders_.end()) it = realFolders_.emplace(folder, resolveSymbolicLinks(folder)).first;
    realFolder = it->second;
  }
  // What resolving the whole path gives: the resolved folder and the name, which is no link.
  return normalizePath(realFolder + path.substr(folder.size()));
}

}  // namespace mcl
