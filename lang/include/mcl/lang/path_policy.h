// Which files a rule file may make the tools read through `include` and `model` paths
// (docs/language.md, "Decisions"; docs/security.md). The check itself is in the analysis
// (MCL019), so mcl-check, mcl-gen and mcl-lsp refuse the same paths.
#pragma once
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace mcl {

struct PathPolicy {
  // false: every path is read, as before confinement existed (mcl-check --no-confine).
  bool confine = true;
  // Folders (absolute or relative to the working directory) that rule files may reach besides
  // their own folder, the entry file's folder and its workspace root: `allowedRoots` of
  // .mcl-check.json, mcl-check/mcl-gen --allow-root, the editor's workspace folders. Absolute
  // paths in a rule file are accepted only inside these.
  std::vector<std::string> allowedRoots;
};

// The workspace root of an entry rule file: the nearest folder above it that holds `.git`;
// else the outermost one that holds `.mcl-check.json`; else the file's own folder.
std::string workspaceRootOf(const std::string& entryFile);

// The policy applied to one program. Built once per analysis from the entry file.
class PathConfinement {
 public:
  PathConfinement(const PathPolicy& policy, const std::string& entryFile);
  // Why the file at `resolved` (normal, absolute), named `written` in the rule file `fromFile`,
  // must not be read; empty when it may. A path that stays inside an allowed folder but leads
  // out of it through a symbolic link is refused too.
  std::string refusal(const std::string& fromFile, const std::string& written, const std::string& resolved) const;
  // The folders every path may lead into (entry folder, workspace root, allowed roots), normal.
  const std::vector<std::string>& roots() const { return roots_; }
  const std::string& workspaceRoot() const { return workspaceRoot_; }

 private:
  bool confine_ = true;
  std::string workspaceRoot_;
  std::vector<std::string> roots_;
  std::vector<std::string> explicitRoots_;  // the allowed roots alone: where absolute paths may go
  std::vector<std::string> realRoots_;      // roots_ with symbolic links resolved (when they exist)
  // `path` with every symbolic link resolved, each folder resolved once per analysis: resolving
  // a whole path reads every component's link (31 parts in one folder cost 190 readlink calls).
  std::string realPathOf(const std::string& path) const;
  mutable std::mutex realFoldersMutex_;
  mutable std::unordered_map<std::string, std::string> realFolders_;
};

// Whether `path` is `folder` or lies below it (both normal and absolute).
bool isInsideFolder(const std::string& path, const std::string& folder);

}  // namespace mcl
