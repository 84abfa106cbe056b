// What `mcl/preview` asks the generator for, and what it gives back. The generator hook is set
// by the mcl-lsp program from engine/ (it runs the same generator as mcl-gen), so that this
// library does not depend on the engine. No JSON and no LSP types: preview_service.cpp
// translates the outcome into the protocol's answer.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mcl/lang/analysis.h"
#include "mcl/lang/source.h"

namespace mcl::lsp {

struct PreviewRequest {
  std::map<std::string, double> values;  // attribute name → value (a boolean as 1 or 0)
  std::map<std::string, std::string> valueNames;  // enum attribute name → the name of its value
  std::uint64_t seed = 0;
  std::string primaryColor, secondaryColor;  // "#rrggbb" or empty
  bool originalColors = false;
};
struct PreviewPart {
  std::uint32_t node = 0;
  std::string model, rule;
  SourceLocation call, ruleDecl;
};
struct PreviewBox {
  float min[3]{}, max[3]{};
  std::string rule;
  std::uint32_t depth = 0;
  SourceLocation call;  // file kNoFile when unknown
};
struct PreviewOutcome {
  std::string glb;  // binary; empty with `error`
  std::vector<PreviewPart> parts;
  std::vector<PreviewBox> boxes;
  std::string error;
  SourceLocation errorWhere;
};
using PreviewGenerator = std::function<PreviewOutcome(const Program& program, const PreviewRequest& request)>;

}  // namespace mcl::lsp
