#include "mcl/project/config.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mcl/lang/codes.h"
#include "mcl/lang/source.h"
#include "mcl/project/glob.h"
#include "mcl/project/policy.h"

namespace mcl::project {
namespace fs = std::filesystem;

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return buffer.str();
}

std::optional<Severity> Config::severityFor(const std::string& code, Severity original) const {
  if (hasFixedSeverity(code)) return original;  // a prefix such as "MCL0" never reaches an error code
  const SeverityOverride* best = nullptr;
  for (const auto& o : severities)
    if (selectorMatches(o.selector, code) && (!best || o.selector.size() > best->selector.size())) best = &o;
  if (!best) return original;
  return best->severity;
}

bool Config::ignores(const std::string& file) const {
  if (ignore.empty()) return false;
  std::string prefix = directory.empty() || directory.back() == '/' ? directory : directory + "/";
  if (file.compare(0, prefix.size(), prefix) != 0) return false;
  std::string relative = file.substr(prefix.size());
  for (const auto& pattern : ignore) {
    if (pattern.find('/') != std::string::npos) {
      std::string p = pattern.rfind("./", 0) == 0 ? pattern.substr(2) : pattern;
      if (p.size() > 1 && p.back() == '/') p += "**";  // "dir/" ignores everything below
      if (globMatch(p, relative)) return true;
      continue;
    }
    // A bare name matches a file name or any folder name on the way (like .gitignore).
    std::size_t start = 0;
    while (start < relative.size()) {
      std::size_t slash = relative.find('/', start);
      if (slash == std::string::npos) slash = relative.size();
      if (globMatch(pattern, relative.substr(start, slash - start))) return true;
      start = slash + 1;
    }
  }
  return false;
}

namespace {

LineColumn lineColumnAt(const std::string& text, std::size_t offset) {
  LineColumn lc;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++lc.line;
      lc.column = 0;
    } else {
      ++lc.column;
    }
  }
  return lc;
}

// "error" … "hint", or "off" (severity left empty); false for anything else.
bool parseSeverityName(const std::string& name, std::optional<Severity>& severity) {
  severity.reset();
  if (name == "error") severity = Severity::Error;
  else if (name == "warning") severity = Severity::Warning;
  else if (name == "info") severity = Severity::Info;
  else if (name == "hint") severity = Severity::Hint;
  else if (name != "off") return false;
  return true;
}

}  // namespace

std::shared_ptr<const Config> parseConfig(const std::string& path, const std::string& text, std::string& error) {
  using nlohmann::json;
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte after the offending character.
    LineColumn lc = lineColumnAt(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    auto colon = what.rfind(": ");
    error = path + ":" + std::to_string(lc.line + 1) + ":" + std::to_string(lc.column + 1) +
            ": invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2));
    return nullptr;
  }
  auto fail = [&](const std::string& message) {
    error = path + ": " + message;
    return nullptr;
  };
  if (!document.is_object()) return fail("the configuration must be a JSON object");
  auto config = std::make_shared<Config>();
  config->path = path;
  config->directory = directoryOf(path);
  for (auto it = document.begin(); it != document.end(); ++it) {
    if (it.key() == "severity") {
      if (!it->is_object()) return fail("\"severity\" must be an object mapping codes to severities");
      for (auto s = it->begin(); s != it->end(); ++s) {
        if (!isKnownSelector(s.key()))
          return fail("\"severity\": '" + s.key() + "' is not a diagnostic code or a prefix of one");
        std::optional<Severity> severity;
        if (!s->is_string() || !parseSeverityName(s->get<std::string>(), severity))
          return fail("\"severity\": the value of '" + s.key() +
                      "' must be one of \"error\", \"warning\", \"info\", \"hint\", \"off\"");
        if (hasFixedSeverity(s.key()) && severity != Severity::Error) {
          // Where the key is written, for the editor's jump-to-location.
          std::size_t at = text.find("\"" + s.key() + "\"");
          LineColumn lc = lineColumnAt(text, at == std::string::npos ? 0 : at);
          error = path + ":" + std::to_string(lc.line + 1) + ":" + std::to_string(lc.column + 1) + ": \"severity\": " +
                  s.key() + " cannot be turned off or lowered: " + std::string(fixedSeverityRemedy(s.key()));
          return nullptr;
        }
        config->severities.push_back({s.key(), severity});
      }
    } else if (it.key() == "ignore") {
      if (!it->is_array()) return fail("\"ignore\" must be an array of path globs");
      for (const auto& glob : *it) {
        if (!glob.is_string() || glob.get<std::string>().empty())
          return fail("\"ignore\" must hold only non-empty strings (path globs)");
        config->ignore.push_back(glob.get<std::string>());
      }
    } else if (it.key() == "allowedRoots") {
      if (!it->is_array()) return fail("\"allowedRoots\" must be an array of folders");
      for (const auto& folder : *it) {
        if (!folder.is_string() || folder.get<std::string>().empty())
          return fail("\"allowedRoots\" must hold only non-empty strings (folders)");
        config->allowedRoots.push_back(resolveRelative(path, folder.get<std::string>()));
      }
    } else if (it.key() == "$schema" || it.key() == "//") {
      // Editors' schema hints and comments are allowed.
    } else {
      return fail("unknown key \"" + it.key() + "\" (known: \"severity\", \"ignore\", \"allowedRoots\")");
    }
  }
  return config;
}

PathPolicy pathPolicyFor(const std::string& rootFile, PathPolicy base, ConfigResolver* configs) {
  if (configs)
    if (auto config = configs->forFile(rootFile))
      base.allowedRoots.insert(base.allowedRoots.end(), config->allowedRoots.begin(), config->allowedRoots.end());
  return base;
}

std::shared_ptr<const Config> ConfigResolver::forFile(const std::string& path) {
  if (explicit_ || !search_) return explicit_;
  return forDirectory(directoryOf(path));
}

std::shared_ptr<const Config> ConfigResolver::forDirectory(const std::string& directory) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto hit = cache_.find(directory);
    if (hit != cache_.end()) return hit->second;
  }
  std::shared_ptr<const Config> found;
  std::string candidate = (fs::path(directory) / kConfigFileName).string();
  std::error_code ec;
  if (fs::is_regular_file(candidate, ec)) {
    std::string error;
    if (auto text = readFile(candidate)) {
      found = parseConfig(candidate, *text, error);
    } else {
      error = candidate + ": cannot be read";
    }
    if (!found) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (std::find(errors_.begin(), errors_.end(), error) == errors_.end()) errors_.push_back(error);
      errorByFile_[candidate] = error;
    }
  } else {
    fs::path parent = fs::path(directory).parent_path();
    if (!parent.empty() && parent.string() != directory) found = forDirectory(parent.string());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  cache_.emplace(directory, found);
  return found;
}

std::optional<std::string> ConfigResolver::errorFor(const std::string& path) {
  if (explicit_ || !search_) return std::nullopt;
  forFile(path);  // reads, and remembers, every configuration on the way up
  std::lock_guard<std::mutex> lock(mutex_);
  for (fs::path folder = directoryOf(path);; folder = folder.parent_path()) {
    const std::string candidate = (folder / kConfigFileName).string();
    auto hit = errorByFile_.find(candidate);
    if (hit != errorByFile_.end()) return hit->second;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) || folder.parent_path() == folder || folder.empty()) return std::nullopt;
  }
}

std::optional<Diagnostic> configurationError(ConfigResolver& configs, const std::string& rootPath) {
  auto error = configs.errorFor(rootPath);
  if (!error) return std::nullopt;
  Diagnostic d;
  d.code = kConfigurationErrorCode;
  d.severity = Severity::Error;
  d.where = {FileId{0}, {0, 0}};
  d.message = "the project configuration is refused, so nothing is generated: " + *error;
  return d;
}

std::vector<std::string> ConfigResolver::errors() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return errors_;
}

}  // namespace mcl::project
