// mcl-check: the validator for MCL rule files. Usage and every option: docs/checker.md.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>

#include "mcl/checker/check.h"
#include "mcl/checker/discovery.h"
#include "mcl/checker/model_cache.h"
#include "mcl/checker/report.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/codes.h"
#include "mcl/lang/source.h"
#include "mcl/project/allocator.h"
#include "mcl/project/config.h"
#include "mcl/project/finalize.h"
#include "mcl/project/policy.h"
#include "mcl/project/version.h"


#ifndef MCL_DOCS_URL
#define MCL_DOCS_URL ""
#endif

namespace {

constexpr int kExitClean = 0;
constexpr int kExitFindings = 1;
constexpr int kExitUsage = 2;

std::vector<std::string> splitSelectors(const std::vector<std::string>& values) {
  std::vector<std::string> selectors;
  for (const std::string& value : values) {
    std::stringstream stream(value);
    std::string item;
    while (std::getline(stream, item, ',')) {
      while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back()))) item.pop_back();
      while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front()))) item.erase(item.begin());
      if (!item.empty()) selectors.push_back(item);
    }
  }
  return selectors;
}

void printCodes() {
  for (const mcl::CodeInfo& info : mcl::diagnosticCodes())
    std::printf("%s  %-7s  %-28s  %s\n", info.code, mcl::severityName(info.severity), info.name, info.title);
}

bool colorWanted(const std::string& mode, bool toFile) {
  if (mode == "always") return true;
  if (mode == "never" || toFile) return false;
  const char* noColor = std::getenv("NO_COLOR");
  const char* term = std::getenv("TERM");
  return isatty(STDOUT_FILENO) && !(noColor && *noColor) && !(term && std::string(term) == "dumb");
}

// --fix and --diff: the fixes of every file, with what is left reported as a check would. With
// --diff they are printed and the exit status is returned; with --fix they are written (a file
// that cannot be written sets `status`) and `report` holds what is left.
std::optional<int> runFixes(const std::vector<std::string>& files, const mcl::checker::CheckOptions& options,
                            mcl::FixPolicy policy, bool diff, mcl::checker::OutputOptions& out,
                            mcl::checker::Report& report, int& status) {
  mcl::checker::FixOutcome outcome = mcl::checker::fixFiles(files, options, policy);
  for (const std::string& path : outcome.reverted)
    std::cerr << "mcl-check: warning: '" << mcl::project::displayPath(path, out.baseDirectory)
              << "': some fixes were not applied because they introduced errors\n";
  if (diff) {
    for (const auto& [path, after] : outcome.fixed)
      std::cout << mcl::checker::unifiedDiff(mcl::project::displayPath(path, out.baseDirectory),
                                             outcome.original.at(path), after);
    for (const auto& error : outcome.report.ioErrors) std::cerr << "mcl-check: error: " << error << "\n";
    if (!outcome.report.ioErrors.empty() || status == kExitUsage) return kExitUsage;
    return outcome.fixed.empty() ? kExitClean : kExitFindings;
  }
  for (const auto& [path, after] : outcome.fixed) {
    std::string error;
    if (!mcl::writeFileAtomically(path, after, error)) {
      std::cerr << "mcl-check: error: " << error << "\n";
      status = kExitUsage;
    }
  }
  out.fixing = true;
  out.fixesApplied = outcome.fixesApplied;
  if (out.format != mcl::checker::Format::Text)  // machine formats keep stdout to themselves
    std::cerr << "mcl-check: fixed " << outcome.fixesApplied << (outcome.fixesApplied == 1 ? " finding" : " findings")
              << " in " << outcome.fixed.size() << (outcome.fixed.size() == 1 ? " file" : " files") << "\n";
  report = std::move(outcome.report);
  return std::nullopt;
}

int run(int argc, char** argv) {
  CLI::App app{"mcl-check: checks MCL rule files and reports what is wrong, where, and how to fix it.",
               "mcl-check"};
  std::vector<std::string> paths, select, ignore, allowRoots;
  std::string format = "text", color = "auto", output, configPath, docsUrl = MCL_DOCS_URL;
  bool werror = false, fix = false, unsafeFixes = false, diff = false, noConfig = false, noModels = false;
  bool listCodes = false, quiet = false, noCache = false, noConfine = false;
  std::string cacheDir = mcl::checker::defaultCacheDirectory();
  unsigned jobs = 0;
  app.add_option("paths", paths, "rule files, folders (every *.mcl below them) and globs");
  app.add_option("--format", format, "output format: text (default), gcc, json, sarif")
      ->check(CLI::IsMember({"text", "gcc", "json", "sarif"}));
  app.add_option("-o,--output", output, "write the report to FILE (atomically) instead of standard output");
  app.add_option("--color", color, "colour the text report: auto (on a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  // One value per occurrence, so `--ignore MCL101 file.mcl` does not take the file as a code.
  app.add_option("--select", select, "report only these codes or code prefixes (comma-separated, repeatable)")
      ->allow_extra_args(false);
  app.add_option("--ignore", ignore, "do not report these codes or code prefixes (comma-separated, repeatable)")
      ->allow_extra_args(false);
  app.add_flag("--werror", werror, "exit with status 1 on warnings too");
  app.add_flag("--fix", fix, "apply the safe fixes, write the files, and report what is left");
  app.add_flag("--unsafe-fixes", unsafeFixes, "with --fix or --diff: apply the unsafe fixes too");
  app.add_flag("--diff", diff, "print the fixes as a unified diff instead of writing them");
  app.add_option("-j,--jobs", jobs, "files checked in parallel (default: one per core)")->check(CLI::Range(1u, 1024u));
  app.add_option("--config", configPath, "use this configuration file for every file instead of searching for .mcl-check.json");
  app.add_flag("--no-config", noConfig, "ignore every .mcl-check.json");
  app.add_option("--allow-root", allowRoots,
                 "let include and model paths reach files under this folder too (repeatable; MCL019)");
  app.add_flag("--no-confine", noConfine, "let include and model paths reach any file (no MCL019)");
  app.add_flag("--no-models", noModels, "do not read model files (skips MCL010-MCL012, MCL105, MCL106, MCL108)");
  app.add_option("--cache-dir", cacheDir, "folder for the part metadata cache (default: $MCL_CHECK_CACHE_DIR, $XDG_CACHE_HOME/mcl-check or ~/.cache/mcl-check)");
  app.add_flag("--no-cache", noCache, "read every part file, neither using nor writing the metadata cache");
  app.add_option("--docs-url", docsUrl, "base URL of the documentation, for the help links in SARIF");
  app.add_flag("-q,--quiet", quiet, "text format: print the findings without the summary");
  app.add_flag("--list-codes", listCodes, "list every diagnostic code with its default severity and exit");
  app.set_version_flag("--version", std::string("mcl-check ") + mcl::project::kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "mcl-check: error: " << e.what() << "\n(run 'mcl-check --help' for the options)\n";
    return kExitUsage;
  }
  if (listCodes) {
    printCodes();
    return kExitClean;
  }
  auto usage = [](const std::string& message) {
    std::cerr << "mcl-check: error: " << message << "\n";
    return kExitUsage;
  };
  if (paths.empty()) return usage("no files given (usage: mcl-check [OPTIONS] PATH...)");
  if (unsafeFixes && !fix && !diff) return usage("--unsafe-fixes needs --fix or --diff");
  if (fix && diff) return usage("--fix and --diff exclude each other (--diff shows what --fix would write)");
  if (noConfig && !configPath.empty()) return usage("--config and --no-config exclude each other");
  std::vector<std::string> selectors[2] = {splitSelectors(select), splitSelectors(ignore)};
  for (const auto& list : selectors)
    for (const std::string& s : list)
      if (!mcl::isKnownSelector(s)) return usage("'" + s + "' is not a diagnostic code or a prefix of one (see --list-codes)");
  for (const std::string& s : selectors[1])
    if (mcl::project::isLockedCode(s))
      return usage("--ignore " + s + ": " + s + " cannot be turned off: " + std::string(mcl::project::fixedSeverityRemedy(s)));

  std::shared_ptr<const mcl::project::Config> explicitConfig;
  if (!configPath.empty()) {
    std::string absolute = mcl::normalizePath(configPath);
    auto text = mcl::project::readFile(absolute);
    if (!text) return usage("cannot read the configuration file '" + configPath + "'");
    std::string error;
    explicitConfig = mcl::project::parseConfig(absolute, *text, error);
    if (!explicitConfig) return usage(error);
  }
  mcl::project::ConfigResolver configs(explicitConfig, !noConfig);

  mcl::checker::Discovery discovery = mcl::checker::discoverFiles(paths, configs);
  int status = kExitClean;
  for (const std::string& error : discovery.errors) {
    std::cerr << "mcl-check: error: " << error << "\n";
    status = kExitUsage;
  }
  if (discovery.files.empty()) {
    if (!discovery.errors.empty()) return kExitUsage;
    if (discovery.ignoredByConfig == 0) return usage("no .mcl files found");
  }

  mcl::checker::CheckOptions options;
  options.select = selectors[0];
  options.ignore = selectors[1];
  options.jobs = jobs;
  options.configs = &configs;
  // The folders named on the command line are the workspace too: `mcl-check examples/` lets
  // examples/<set>/ use examples/common/.
  options.paths.confine = !noConfine;
  options.paths.allowedRoots = allowRoots;
  for (const std::string& path : paths)
    if (std::filesystem::is_directory(path)) options.paths.allowedRoots.push_back(mcl::normalizePath(path));
  mcl::engine::PartCache parts;
  mcl::checker::CachedModelProvider cachedParts(parts, noCache ? std::string() : cacheDir,
                                                mcl::checker::currentToolStamp(mcl::project::kVersion));
  if (!noModels) options.models = &cachedParts;

  mcl::checker::OutputOptions out;
  out.format = *mcl::checker::parseFormat(format);
  out.color = out.format == mcl::checker::Format::Text && colorWanted(color, !output.empty());
  out.docsUrl = docsUrl;
  if (!out.docsUrl.empty() && out.docsUrl.back() != '/') out.docsUrl += '/';
  std::error_code ec;
  out.baseDirectory = std::filesystem::current_path(ec).string();

  mcl::checker::Report report;
  if (fix || diff) {
    const auto policy = unsafeFixes ? mcl::FixPolicy::SafeAndUnsafe : mcl::FixPolicy::SafeOnly;
    if (const auto diffStatus = runFixes(discovery.files, options, policy, diff, out, report, status)) return *diffStatus;
  } else {
    report = mcl::checker::check(discovery.files, options);
  }
  for (const std::string& error : configs.errors()) {
    std::cerr << "mcl-check: error: " << error << "\n";
    status = kExitUsage;
  }
  for (const std::string& error : report.ioErrors) {
    std::cerr << "mcl-check: error: " << error << "\n";
    status = kExitUsage;
  }

  std::ostringstream buffer;
  std::ostream& sink = output.empty() ? std::cout : static_cast<std::ostream&>(buffer);
  out.summary = !quiet;
  mcl::checker::writeReport(sink, report, out);
  if (!output.empty()) {
    std::string error;
    if (!mcl::writeFileAtomically(mcl::normalizePath(output), buffer.str(), error)) {
      std::cerr << "mcl-check: error: " << error << "\n";
      return kExitUsage;
    }
  }
  if (status == kExitUsage) return status;
  // The rule mcl-gen and the editor's preview apply too: a file with an error left is not generated.
  bool failing = !mcl::project::mayGenerate(report.diagnostics) || (werror && report.count(mcl::Severity::Warning) > 0);
  return failing ? kExitFindings : kExitClean;
}

}  // namespace

int main(int argc, char** argv) {
  mcl::project::keepFreedMemoryForReuse();
  mcl::project::startHeapOnHugePages();
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "mcl-check: internal error: " << e.what() << "\n";
    return kExitUsage;
  }
}
