#include "session.h"

#include <filesystem>
#include <sstream>

#include "mcl/lang/source.h"
#include "mcl/project/finalize.h"
#include "mcl/project/overlay_loader.h"
#include "mcl/project/render.h"

namespace mcl::python {

Session::Session(const std::string& path, const std::optional<std::string>& text, const LoadOptions& options)
    : path_(normalizePath(std::filesystem::absolute(path).string())),
      parts_(std::make_unique<engine::PartCache>(engine::LoadLimits{}, engine::PartCache::Describe::WholePart)) {
  project::OverlayLoader loader([this, &text](const std::string& file) -> const std::string* {
    return text && file == path_ ? &*text : nullptr;
  });
  AnalysisOptions analysis;
  analysis.models = parts_.get();
  PathPolicy paths;
  paths.allowedRoots = options.allowedRoots;
  analysis.paths = project::pathPolicyFor(path_, paths, &configs_);
  program_ = analyze(path_, loader, analysis);
  // The same steps and the same rule as mcl-gen and mcl-check: finalize, then no error left.
  project::FinalizeOptions finalizing;
  finalizing.configs = &configs_;
  project::finalize(*program_, finalizing);
  configErrors_ = configs_.errors();
  diagnostics_ = program_->diagnostics;
  if (!configErrors_.empty() || !project::mayGenerate(diagnostics_)) {
    blocker_ = project::generationBlocker(diagnostics_);
    return;
  }
  std::vector<Diagnostic> compileErrors;
  compiled_ = engine::CompiledProgram::compile(*program_, engine::partSource(*parts_), compileErrors);
  const std::size_t firstCompileError = diagnostics_.size();
  diagnostics_.insert(diagnostics_.end(), compileErrors.begin(), compileErrors.end());
  if (!compiled_ && diagnostics_.size() > firstCompileError) blocker_ = &diagnostics_[firstCompileError];
}

Session::~Session() {
  idle_.clear();
  compiled_.reset();
}

bool Session::generate(const engine::GenerationRequest& request, engine::Scene& scene,
                       std::vector<Diagnostic>& errors) {
  std::unique_ptr<engine::Generator> generator;
  {
    std::lock_guard<std::mutex> lock(idleMutex_);
    if (!idle_.empty()) {
      generator = std::move(idle_.back());
      idle_.pop_back();
    }
  }
  if (!generator) generator = std::make_unique<engine::Generator>(compiled_);
  const bool ok = generator->generate(request, scene, errors);
  std::lock_guard<std::mutex> lock(idleMutex_);
  idle_.push_back(std::move(generator));
  return ok;
}

std::string Session::describe(const Diagnostic& d) const {
  std::ostringstream out;
  project::RenderOptions render;
  render.style = project::RenderStyle::Gcc;
  render.tool = "mcl";
  const Program* program = program_.get();
  project::renderDiagnostic(
      out, d, [program](FileId id) { return id < program->files.size() ? &program->file(id) : nullptr; }, render);
  std::string text = out.str();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

}  // namespace mcl::python
