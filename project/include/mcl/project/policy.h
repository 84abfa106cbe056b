// Which findings no setting may hide, and why.
//
// Every error of the analysis leaves the program incomplete for the generator (an unresolved
// name, a missing part, a path that was not read): so a configuration cannot turn off or lower a
// code whose severity is "error", and a suppression comment does not cover one. Otherwise
// mcl-check would pass a program mcl-gen cannot build. MCL019 is stricter still: it decides
// which files are read at all, so not even mcl-check's --select/--ignore drop it.
#pragma once
#include <string_view>

namespace mcl::project {

// True for a code whose findings are errors in every tool, whatever the configuration or the
// suppression comments say (the codes whose default severity is "error").
bool hasFixedSeverity(std::string_view code);

// True for a code no setting at all removes, --select/--ignore included: MCL019.
bool isLockedCode(std::string_view code);

// What to do instead of turning `code` off, for the messages that refuse it.
std::string_view fixedSeverityRemedy(std::string_view code);

}  // namespace mcl::project
