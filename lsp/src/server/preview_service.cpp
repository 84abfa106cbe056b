#include "preview_service.h"

#include "mcl/lsp/language_server.h"

namespace mcl::lsp {

using namespace protocol;

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                 static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

PreviewRequest previewRequestOf(const PreviewParams& params) {
  PreviewRequest request;
  for (const auto& [name, value] : params.values) {
    if (const auto* valueName = std::get_if<std::string>(&value)) request.valueNames[name] = *valueName;
    else request.values[name] = std::holds_alternative<bool>(value) ? (std::get<bool>(value) ? 1.0 : 0.0) : std::get<double>(value);
  }
  request.seed = params.seed;
  request.primaryColor = params.primaryColor.value_or(std::string());
  request.secondaryColor = params.secondaryColor.value_or(std::string());
  request.originalColors = params.originalColors.value_or(false);
  return request;
}

PreviewResult previewOf(const Program& program, const std::string& path, ColumnUnit unit, const PreviewGenerator& generator,
                        const PreviewRequest& request, const std::function<std::string(const std::string&)>& uriOf) {
  PreviewResult result;
  // A range in the previewed file, or in another file of the program (then also its uri).
  auto placeOf = [&](const SourceLocation& where, std::optional<std::string>& uri) {
    Range range;
    if (where.file >= program.files.size()) return range;
    const SourceFile& f = program.file(where.file);
    range = {toPosition(f.lines.toLineColumn(where.range.begin, unit)), toPosition(f.lines.toLineColumn(where.range.end, unit))};
    if (f.path != path) uri = uriOf(f.path);
    return range;
  };
  auto fail = [&](const std::string& message, const SourceLocation& where) {
    PreviewError& error = result.error.emplace();
    error.message = message;
    error.range = placeOf(where, error.uri);
    return result;
  };
  // Errors without a place (a limit) point at the start declaration.
  auto placed = [&](SourceLocation where) {
    if (where.file == kNoFile && program.startDecl) where = {0, program.startDecl->range};
    return where;
  };
  for (const auto& diag : program.diagnostics)
    if (diag.severity == Severity::Error) return fail(diag.code + " " + diag.message, placed(diag.where));
  if (!generator)
    return fail("this mcl-lsp was built without the generator",
                {0, program.startDecl ? program.startDecl->range : TextRange{}});
  PreviewOutcome outcome = generator(program, request);
  if (!outcome.error.empty()) return fail(outcome.error, placed(outcome.errorWhere));
  result.glb = base64(outcome.glb);
  for (const auto& part : outcome.parts) {
    PreviewNode& node = result.nodes.emplace_back();
    node.node = part.node;
    node.name = part.model;
    node.rule = part.rule;
    node.range = placeOf(part.call, node.uri);
    std::optional<std::string> ruleUri;  // the rule holds the call: same file
    node.ruleRange = placeOf(part.ruleDecl, ruleUri);
  }
  result.containers.emplace();
  for (const auto& box : outcome.boxes) {
    PreviewContainer& c = result.containers->emplace_back();
    std::copy(std::begin(box.min), std::end(box.min), c.min.begin());
    std::copy(std::begin(box.max), std::end(box.max), c.max.begin());
    c.rule = box.rule;
    c.depth = box.depth;
    if (box.call.file < program.files.size()) c.range = placeOf(box.call, c.uri);
  }
  return result;
}

}  // namespace mcl::lsp
