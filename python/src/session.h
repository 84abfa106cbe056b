// The C++ side of mcl.Program: one rule file analysed, finalized and compiled exactly as mcl-gen
// does it, plus the generators that Python threads borrow. Knows nothing of Python.
#pragma once
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/engine/scene.h"
#include "mcl/lang/analysis.h"
#include "mcl/project/config.h"

namespace mcl::python {

struct LoadOptions {
  std::vector<std::string> allowedRoots;  // mcl-gen --allow-root
};

class Session {
 public:
  // Reads `path` from disk, or — when `text` is given — takes `text` as that file's contents
  // (includes and parts still come from the disk, relative to `path`).
  Session(const std::string& path, const std::optional<std::string>& text, const LoadOptions& options);
  ~Session();

  const std::string& path() const { return path_; }
  const Program& program() const { return *program_; }
  // The finalized findings, then the compile errors (a part that cannot be loaded).
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // Refusals of .mcl-check.json; any of them stops generation, as in every tool.
  const std::vector<std::string>& configErrors() const { return configErrors_; }
  // The error that stops generation (project::generationBlocker, else a compile error), or null.
  const Diagnostic* blocker() const { return blocker_; }
  // Null when the program may not be generated.
  const std::shared_ptr<const engine::CompiledProgram>& compiled() const { return compiled_; }

  // One generation on a borrowed generator; safe from any number of threads at once.
  bool generate(const engine::GenerationRequest& request, engine::Scene& scene, std::vector<Diagnostic>& errors);

  // "path:line:col: error[CODE]: message" (the gcc form every tool prints).
  std::string describe(const Diagnostic& d) const;

 private:
  std::string path_;
  std::unique_ptr<engine::PartCache> parts_;
  project::ConfigResolver configs_;
  std::unique_ptr<Program> program_;  // outlives compiled_ (declared first, destroyed last)
  std::shared_ptr<const engine::CompiledProgram> compiled_;
  std::vector<Diagnostic> diagnostics_;
  std::vector<std::string> configErrors_;
  const Diagnostic* blocker_ = nullptr;
  std::mutex idleMutex_;
  std::vector<std::unique_ptr<engine::Generator>> idle_;
};

}  // namespace mcl::python
