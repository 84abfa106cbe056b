// The one table of diagnostic codes every tool can print: code, default severity, a rule name
// and a short title. SARIF rule metadata, `mcl-check --list-codes`, configuration validation and
// suppression comments all read it. Each code is documented in docs/diagnostics.md.
#pragma once
#include <string_view>
#include <vector>

#include "mcl/lang/diagnostic.h"

namespace mcl {

struct CodeInfo {
  const char* code;         // "MCL002"
  Severity severity;        // default severity
  const char* name;         // "UnknownRule": stable PascalCase name (SARIF reportingDescriptor.name)
  const char* title;        // "unknown rule": one line, lower case, no full stop
};

// Every code, sorted by code.
const std::vector<CodeInfo>& diagnosticCodes();
const CodeInfo* findCode(std::string_view code);

// A code selector is a code ("MCL101") or a prefix of codes ("MCL1", "MCL"), case-insensitive.
bool selectorMatches(std::string_view selector, std::string_view code);
// True when `selector` matches at least one code of the table.
bool isKnownSelector(std::string_view selector);

}  // namespace mcl
