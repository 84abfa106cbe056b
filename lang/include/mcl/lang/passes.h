// The analysis's passes as data: which pass reports which codes (lang/src/passes/pass.h has the
// passes themselves). For tools that list codes by pass, and for the tests that hold every code to
// exactly one owner.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "mcl/lang/codes.h"

namespace mcl {

struct PassInfo {
  std::string name;  // "resolve", "graph", "unused", "models", "naming"
  std::vector<Code> codes;
};

// The resolver first, then the check passes in the order they run.
std::vector<PassInfo> analysisPasses();
// The owners of the codes the analysis does not report: the parser, the project layer (suppression
// comments) and the engine (generation errors).
std::vector<PassInfo> ownersOutsideAnalysis();

// Reports, since the process started, of a code that the reporting pass does not declare, and a
// description of the last one. Zero in every test run.
std::size_t undeclaredReports();
std::string lastUndeclaredReport();

}  // namespace mcl
