// What a program may make the tools read: include and model paths confined to the workspace
// (MCL019, path_policy.h) and the size limits of rule files and programs (MCL020).
#include "analysis_internal.h"

namespace mcl::detail {

namespace {

std::string describeBytes(std::size_t bytes) {
  const std::string exact = std::to_string(bytes) + " bytes";
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB (" + exact + ")";
  return exact;
}

std::string fileName(const std::string& path) { return path.substr(path.rfind('/') + 1); }

}  // namespace

bool Analyzer::refusePath(FileId file, TextRange range, const char* kind, const std::string& written,
                          const std::string& resolved) {
  const std::string why = paths_ ? paths_->refusal(program_.file(file).path, written, resolved) : std::string();
  if (why.empty()) return false;
  auto& d = report(codes::PathOutsideWorkspace, file, range,
                   std::string(kind) + " path '" + written + "' is not allowed: " + why);
  std::string folders;
  for (const auto& root : paths_->roots()) folders += (folders.empty() ? "'" : ", '") + root + "'";
  note(d, file, range, "rule files may read files under " + folders + " and their own folder; it was not read");
  return true;
}

bool Analyzer::refuseText(FileId file, TextRange range, const std::string& path, std::size_t bytes) {
  std::string message;
  if (bytes > options_.maxFileBytes) {
    message = "'" + fileName(path) + "' is larger than the limit of " + describeBytes(options_.maxFileBytes) +
              " for one rule file; it is not analysed";
  } else if (program_.files.size() >= options_.maxFiles) {
    message = "the program already has " + std::to_string(program_.files.size()) + " files, the limit; '" +
              fileName(path) + "' is not included";
  } else if (programBytes_ + bytes > options_.maxProgramBytes) {
    message = "with '" + fileName(path) + "' the files of the program would hold more than the limit of " +
              describeBytes(options_.maxProgramBytes) + "; it is not included";
  } else {
    return false;
  }
  report(codes::InputLimit, file, range, message);
  return true;
}

}  // namespace mcl::detail
