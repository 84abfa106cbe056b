// The one table of diagnostic codes every tool can print: code, default severity, a rule name
// and a short title. SARIF rule metadata, `mcl-check --list-codes`, configuration validation and
// suppression comments all read it. Each code is documented in docs/diagnostics.md.
//
// Code sites name a code by its typed handle, `codes::UnknownRule`, never by its string: the
// handles are generated from the same list as the table, so a name, a number and a default
// severity cannot drift apart, and a misspelt handle does not compile.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mcl/lang/diagnostic.h"

namespace mcl {

// X(number, default severity, Name, title), sorted by number. MCL0xx: the parser, the loader and
// the analysis's errors; MCL1xx: the analysis's warnings; MCL2xx: the generator's errors.
#define MCL_DIAGNOSTIC_CODES(X) \
  X(001, Error, SyntaxError, "syntax error") \
  X(002, Error, UnknownRule, "unknown rule") \
  X(003, Error, UnknownModel, "unknown model") \
  X(004, Error, UnknownVariable, "unknown variable") \
  X(005, Error, NoMatchingOverload, "no overload of a built-in takes these arguments") \
  X(006, Error, UnknownFunction, "unknown function") \
  X(007, Error, ParentWithoutContainer, "'parent' where no parent container exists") \
  X(008, Error, DuplicateDefinition, "name defined twice") \
  X(009, Error, StartProblem, "no start rule, more than one, or an unknown one") \
  X(010, Error, ModelFileNotFound, "model file not found") \
  X(011, Error, ModelFileUnreadable, "model file cannot be read as COLLADA or glTF") \
  X(012, Error, UnknownAnchor, "unknown anchor on a model") \
  X(013, Error, InvalidAttributeDeclaration, "invalid attribute declaration") \
  X(014, Error, TypeMismatch, "type mismatch") \
  X(015, Error, InvalidAlignment, "unknown alignment, or two on one axis") \
  X(016, Error, IncludeProblem, "include file not found, or include cycle") \
  X(017, Error, UnstoppableRecursion, "rule recursion that nothing can stop") \
  X(018, Error, WrongNameCase, "name with the wrong initial case for its kind") \
  X(019, Error, PathOutsideWorkspace, "include or model path (or a file a glTF part names) that is absolute or leads outside the workspace") \
  X(020, Error, InputLimit, "rule file or program larger than a limit") \
  X(021, Error, WrongArgumentCount, "rule called with the wrong number of arguments") \
  X(022, Error, ArgumentTypeMismatch, "argument of the wrong kind for a rule's parameter") \
  X(023, Error, DuplicateParameter, "parameter declared twice in one rule") \
  X(024, Error, UnknownAnchorOfArgument, "unknown anchor on a model passed to a model parameter") \
  X(025, Error, InvalidEnumDeclaration, "enum attribute without values, with a value twice or a default not among them") \
  X(026, Error, UnknownEnumValue, "value that the enum attribute does not have") \
  X(027, Error, UnknownFinish, "unknown paint finish") \
  X(101, Warning, UnreachableRule, "rule not reachable from start") \
  X(102, Warning, UnusedModel, "model never rendered") \
  X(103, Warning, UnusedAttribute, "attribute never used") \
  X(104, Warning, ConstantCondition, "condition always true or always false") \
  X(105, Warning, UnknownShapeKey, "shape key name found in no model") \
  X(106, Warning, ShapeKeyGap, "shape key missing on a touching neighbour part") \
  X(107, Warning, SuspiciousQuantifier, "quantifier that is not a whole number or may be negative") \
  X(108, Warning, SnapToUnrenderedModel, "snap to a model not rendered in this container or an ancestor") \
  X(109, Warning, PossibleDivisionByZero, "division by zero possible") \
  X(110, Warning, EmptyContainerSubtree, "container subtree that renders nothing") \
  X(111, Warning, UnusedSuppression, "suppression comment that suppresses nothing") \
  X(112, Warning, InvalidSuppression, "suppression comment without a valid code") \
  X(113, Warning, UnusedParameter, "parameter never used in its rule") \
  X(114, Warning, ParameterShadowsAttribute, "parameter named like an attribute, which it hides in its rule") \
  X(115, Warning, FinishOutOfRange, "paint finish value that may lie outside [0, 1]") \
  X(201, Error, InvalidAttributeValue, "attribute value unknown, of the wrong type or outside its range") \
  X(202, Error, DepthLimit, "containers nested deeper than the depth limit") \
  X(203, Error, ContainerLimit, "more containers than the limit") \
  X(204, Error, TriangleLimit, "more triangles than the limit") \
  X(205, Error, NegativeQuantifier, "negative or undefined quantifier") \
  X(206, Error, SnapTargetMissing, "snap to a model not rendered here or to a missing anchor") \
  X(207, Error, PartNotLoadable, "a rendered part cannot be loaded") \
  X(208, Error, InvalidNumber, "scale, size or weight that is not a finite number") \
  X(209, Error, ProgramHasErrors, "the program has analysis errors; nothing is generated")

struct CodeInfo {
  const char* code;         // "MCL002"
  Severity severity;        // default severity
  const char* name;         // "UnknownRule": stable PascalCase name (SARIF reportingDescriptor.name)
  const char* title;        // "unknown rule": one line, lower case, no full stop
};

// One enumerator per code, in table order.
enum class CodeId : std::uint8_t {
#define MCL_CODE_ID(number, severity, name, title) name,
  MCL_DIAGNOSTIC_CODES(MCL_CODE_ID)
#undef MCL_CODE_ID
};

namespace detail {
inline constexpr CodeInfo kCodeTable[] = {
#define MCL_CODE_ROW(number, severity, name, title) {"MCL" #number, Severity::severity, #name, title},
    MCL_DIAGNOSTIC_CODES(MCL_CODE_ROW)
#undef MCL_CODE_ROW
};
}  // namespace detail

inline constexpr std::size_t kCodeCount = sizeof(detail::kCodeTable) / sizeof(detail::kCodeTable[0]);

// A typed handle on one row of the table.
class Code {
 public:
  constexpr explicit Code(CodeId id) : id_(id) {}
  constexpr CodeId id() const { return id_; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(id_); }
  constexpr const CodeInfo& info() const { return detail::kCodeTable[index()]; }
  constexpr const char* code() const { return info().code; }  // "MCL002"
  constexpr Severity severity() const { return info().severity; }
  constexpr const char* name() const { return info().name; }
  friend constexpr bool operator==(Code a, Code b) { return a.id_ == b.id_; }
  friend constexpr bool operator!=(Code a, Code b) { return a.id_ != b.id_; }

 private:
  CodeId id_;
};

namespace codes {
#define MCL_CODE_HANDLE(number, severity, name, title) inline constexpr Code name{CodeId::name};
MCL_DIAGNOSTIC_CODES(MCL_CODE_HANDLE)
#undef MCL_CODE_HANDLE
}  // namespace codes

// A finding of `code` at its default severity.
Diagnostic makeDiagnostic(Code code, SourceLocation where, std::string message);
// Whether `d` is a finding of `code`.
inline bool hasCode(const Diagnostic& d, Code code) { return d.code == code.code(); }

// Every code, sorted by code.
const std::vector<CodeInfo>& diagnosticCodes();
const CodeInfo* findCode(std::string_view code);
// The handle of `code` ("MCL101", exact), or none.
std::optional<Code> codeNamed(std::string_view code);

// A code selector is a code ("MCL101") or a prefix of codes ("MCL1", "MCL"), case-insensitive.
bool selectorMatches(std::string_view selector, std::string_view code);
// True when `selector` matches at least one code of the table.
bool isKnownSelector(std::string_view selector);

}  // namespace mcl
