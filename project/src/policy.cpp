#include "mcl/project/policy.h"

#include "mcl/lang/codes.h"

namespace mcl::project {

bool hasFixedSeverity(std::string_view code) {
  const CodeInfo* info = findCode(code);
  return info && info->severity == Severity::Error;
}

bool isLockedCode(std::string_view code) { return code == codes::PathOutsideWorkspace.code(); }

std::string_view fixedSeverityRemedy(std::string_view code) {
  if (code == codes::PathOutsideWorkspace.code())
    return "it decides which files are read; add the folder to \"allowedRoots\" in .mcl-check.json "
           "(or pass --allow-root) instead";
  if (code == codes::ModelFileNotFound.code() || code == codes::ModelFileUnreadable.code())
    return "without the part nothing can be generated; fix the model path or the part file instead "
           "(mcl-check --no-models checks the rules without reading parts)";
  return "the generator cannot build a program with this error; fix the rule file instead";
}

}  // namespace mcl::project
