#include "mcl/lang/codes.h"

#include <algorithm>
#include <cctype>

namespace mcl {

const std::vector<CodeInfo>& diagnosticCodes() {
  static const std::vector<CodeInfo> codes = {
      {"MCL001", Severity::Error, "SyntaxError", "syntax error"},
      {"MCL002", Severity::Error, "UnknownRule", "unknown rule"},
      {"MCL003", Severity::Error, "UnknownModel", "unknown model"},
      {"MCL004", Severity::Error, "UnknownVariable", "unknown variable"},
      {"MCL005", Severity::Error, "NoMatchingOverload", "no overload of a built-in takes these arguments"},
      {"MCL006", Severity::Error, "UnknownFunction", "unknown function"},
      {"MCL007", Severity::Error, "ParentWithoutContainer", "'parent' where no parent container exists"},
      {"MCL008", Severity::Error, "DuplicateDefinition", "name defined twice"},
      {"MCL009", Severity::Error, "StartProblem", "no start rule, more than one, or an unknown one"},
      {"MCL010", Severity::Error, "ModelFileNotFound", "model file not found"},
      {"MCL011", Severity::Error, "ModelFileUnreadable", "model file cannot be read as COLLADA or glTF"},
      {"MCL012", Severity::Error, "UnknownAnchor", "unknown anchor on a model"},
      {"MCL013", Severity::Error, "InvalidAttributeDeclaration", "invalid attribute declaration"},
      {"MCL014", Severity::Error, "TypeMismatch", "type mismatch"},
      {"MCL015", Severity::Error, "InvalidAlignment", "unknown alignment, or two on one axis"},
      {"MCL016", Severity::Error, "IncludeProblem", "include file not found, or include cycle"},
      {"MCL017", Severity::Error, "UnstoppableRecursion", "rule recursion that nothing can stop"},
      {"MCL018", Severity::Error, "WrongNameCase", "name with the wrong initial case for its kind"},
      {"MCL019", Severity::Error, "PathOutsideWorkspace", "include or model path (or a file a glTF part names) that is absolute or leads outside the workspace"},
      {"MCL020", Severity::Error, "InputLimit", "rule file or program larger than a limit"},
      {"MCL101", Severity::Warning, "UnreachableRule", "rule not reachable from start"},
      {"MCL102", Severity::Warning, "UnusedModel", "model never rendered"},
      {"MCL103", Severity::Warning, "UnusedAttribute", "attribute never used"},
      {"MCL104", Severity::Warning, "ConstantCondition", "condition always true or always false"},
      {"MCL105", Severity::Warning, "UnknownShapeKey", "shape key name found in no model"},
      {"MCL106", Severity::Warning, "ShapeKeyGap", "shape key missing on a touching neighbour part"},
      {"MCL107", Severity::Warning, "SuspiciousQuantifier", "quantifier that is not a whole number or may be negative"},
      {"MCL108", Severity::Warning, "SnapToUnrenderedModel", "snap to a model not rendered in this container or an ancestor"},
      {"MCL109", Severity::Warning, "PossibleDivisionByZero", "division by zero possible"},
      {"MCL110", Severity::Warning, "EmptyContainerSubtree", "container subtree that renders nothing"},
      {"MCL111", Severity::Warning, "UnusedSuppression", "suppression comment that suppresses nothing"},
      {"MCL112", Severity::Warning, "InvalidSuppression", "suppression comment without a valid code"},
      // Generation errors: reported by the generator (mcl-gen, the editor's preview) at run time.
      {"MCL201", Severity::Error, "InvalidAttributeValue", "attribute value unknown, of the wrong type or outside its range"},
      {"MCL202", Severity::Error, "DepthLimit", "containers nested deeper than the depth limit"},
      {"MCL203", Severity::Error, "ContainerLimit", "more containers than the limit"},
      {"MCL204", Severity::Error, "TriangleLimit", "more triangles than the limit"},
      {"MCL205", Severity::Error, "NegativeQuantifier", "negative or undefined quantifier"},
      {"MCL206", Severity::Error, "SnapTargetMissing", "snap to a model not rendered here or to a missing anchor"},
      {"MCL207", Severity::Error, "PartNotLoadable", "a rendered part cannot be loaded"},
      {"MCL208", Severity::Error, "InvalidNumber", "scale, size or weight that is not a finite number"},
      {"MCL209", Severity::Error, "ProgramHasErrors", "the program has analysis errors; nothing is generated"},
  };
  return codes;
}

const CodeInfo* findCode(std::string_view code) {
  for (const auto& info : diagnosticCodes())
    if (selectorMatches(code, info.code) && code.size() == std::string_view(info.code).size()) return &info;
  return nullptr;
}

bool selectorMatches(std::string_view selector, std::string_view code) {
  if (selector.empty() || selector.size() > code.size()) return false;
  for (std::size_t i = 0; i < selector.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(selector[i])) != std::toupper(static_cast<unsigned char>(code[i])))
      return false;
  return true;
}

bool isKnownSelector(std::string_view selector) {
  const auto& codes = diagnosticCodes();
  return std::any_of(codes.begin(), codes.end(),
                     [&](const CodeInfo& info) { return selectorMatches(selector, info.code); });
}

}  // namespace mcl
