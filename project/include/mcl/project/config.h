// `.mcl-check.json`: per-folder settings of every tool (mcl-check, mcl-gen, mcl-lsp), found by
// walking up from each rule file.
// The nearest file wins (no merging), so a sub-project can set its own rules. Schema: docs/checker.md.
//
//   {
//     "severity": { "MCL101": "error", "MCL1": "warning", "MCL103": "off" },
//     "ignore": ["generated/**", "*.draft.mcl"],
//     "allowedRoots": ["../shared-parts"]
//   }
#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mcl/lang/diagnostic.h"
#include "mcl/lang/path_policy.h"

namespace mcl::project {

inline constexpr const char* kConfigFileName = ".mcl-check.json";

struct SeverityOverride {
  std::string selector;             // a code or code prefix
  std::optional<Severity> severity; // nullopt: "off"
};

struct Config {
  std::string path;       // the configuration file (absolute)
  std::string directory;  // its folder; "ignore" globs are relative to it
  std::vector<SeverityOverride> severities;
  std::vector<std::string> ignore;
  // Folders (normal, absolute; written relative to `directory`) that include and model paths
  // may reach besides the workspace (PathPolicy::allowedRoots).
  std::vector<std::string> allowedRoots;

  // The severity `code` gets under this configuration: the override with the longest matching
  // selector, else `original`; nullopt when the code is turned off. A code of fixed severity
  // (policy.h) always keeps `original`.
  std::optional<Severity> severityFor(const std::string& code, Severity original) const;
  // True when `path` (absolute) lies under `directory` and matches an "ignore" glob. A glob
  // without '/' is matched against the file name and against every folder name on the way.
  bool ignores(const std::string& path) const;
};

// Parses the text of a configuration file. On failure returns nullptr and sets `error` to
// "path:line:col: message" (also when a code of fixed severity is turned off or lowered).
std::shared_ptr<const Config> parseConfig(const std::string& path, const std::string& text, std::string& error);

// Finds and caches the configuration for each folder. Safe to use from several threads.
class ConfigResolver {
 public:
  // `explicitConfig`: use this one file for everything (no search). `search`: false disables
  // configuration files altogether.
  explicit ConfigResolver(std::shared_ptr<const Config> explicitConfig = nullptr, bool search = true)
      : explicit_(std::move(explicitConfig)), search_(search) {}

  // The configuration that applies to the file at `path` (absolute), or nullptr. Errors in a
  // configuration file are remembered (see errors()) and that folder is treated as unconfigured.
  std::shared_ptr<const Config> forFile(const std::string& path);
  std::vector<std::string> errors() const;
  // Why the nearest configuration file of `path` was refused ("file:line:col: message"), or
  // nullopt when it was read (or there is none).
  std::optional<std::string> errorFor(const std::string& path);

 private:
  std::shared_ptr<const Config> forDirectory(const std::string& directory);

  std::shared_ptr<const Config> explicit_;
  bool search_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const Config>> cache_;  // folder → nearest config or null
  std::vector<std::string> errors_;
  std::map<std::string, std::string> errorByFile_;  // refused configuration file → why
};

// The code of the finding the language server shows in a rule file whose configuration was
// refused (the command-line tools stop with a usage error instead). Not a diagnostic code of the
// language: no suppression, severity override or selector applies to it.
inline constexpr const char* kConfigurationErrorCode = "config";

// That finding for the rule file `rootPath`, or nullopt when its configuration is fine.
std::optional<Diagnostic> configurationError(ConfigResolver& configs, const std::string& rootPath);

// `base` with the allowedRoots of the configuration that applies to `rootFile` added: the path
// policy mcl-check and mcl-lsp analyse that file under.
PathPolicy pathPolicyFor(const std::string& rootFile, PathPolicy base, ConfigResolver* configs);

// Reads a whole file; nullopt when it cannot be read.
std::optional<std::string> readFile(const std::string& path);

}  // namespace mcl::project
