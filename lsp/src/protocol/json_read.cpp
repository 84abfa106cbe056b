// Reading params: shapes and types are checked here, once, and a wrong one is reported by the
// path of the field it is in.
#include <cmath>

#include "mcl/lsp/protocol/json.h"

namespace mcl::lsp::protocol {

namespace {
const Json& nullJson() {
  static const Json value;
  return value;
}
}  // namespace

Field Field::operator[](const char* key) const {
  std::string path = path_ + "." + key;
  if (!value_->is_object()) return Field(nullJson(), std::move(path));
  auto it = value_->find(key);
  return Field(it == value_->end() ? nullJson() : *it, std::move(path));
}

void Field::fail(const std::string& what) const { throw ParamsError(path_ + " " + what); }

const Json& Field::object() const {
  if (!value_->is_object()) fail("must be an object");
  return *value_;
}

const Json& Field::array() const {
  if (!value_->is_array()) fail("must be an array");
  return *value_;
}

Field Field::at(std::size_t index) const { return Field(array()[index], path_ + "[" + std::to_string(index) + "]"); }

std::string Field::string() const {
  if (!value_->is_string()) fail("must be a string");
  return value_->get<std::string>();
}

bool Field::boolean() const {
  if (!value_->is_boolean()) fail("must be a boolean");
  return value_->get<bool>();
}

double Field::number() const {
  if (!value_->is_number()) fail("must be a number");
  return value_->get<double>();
}

std::int64_t Field::integer() const {
  if (value_->is_number_integer()) return value_->get<std::int64_t>();
  double d = number();
  if (!(d >= -9.2e18 && d <= 9.2e18)) fail("is out of range");
  return static_cast<std::int64_t>(d);
}

std::uint32_t Field::coordinate() const {
  double d = number();
  if (!(d >= 0)) return 0;
  return d > 4e9 ? 4000000000u : static_cast<std::uint32_t>(d);
}

void from_json(const Field&, NoParams&) {}

void from_json(const Field& in, Position& out) {
  in.object();
  out.line = in["line"].coordinate();
  out.character = in["character"].coordinate();
}

void from_json(const Field& in, Range& out) {
  in.object();
  from_json(in["start"], out.start);
  from_json(in["end"], out.end);
}

void from_json(const Field& in, TextDocumentIdentifier& out) {
  in.object();
  out.uri = in["uri"].string();
}

void from_json(const Field& in, TextDocumentPositionParams& out) {
  from_json(in["textDocument"], out.textDocument);
  from_json(in["position"], out.position);
}

void from_json(const Field& in, InitializeParams& out) {
  // Capabilities are read leniently: what a client leaves out or spells differently is a
  // capability it does not have.
  auto walk = [&](std::initializer_list<const char*> keys) {
    const Json* at = &in.json();
    for (const char* key : keys) {
      if (!at->is_object()) return &nullJson();
      auto it = at->find(key);
      at = it == at->end() ? &nullJson() : &*it;
    }
    return at;
  };
  if (const Json* encodings = walk({"capabilities", "general", "positionEncodings"}); encodings->is_array())
    for (const auto& e : *encodings)
      if (e.is_string()) out.positionEncodings.push_back(e.get<std::string>());
  out.pullDiagnostics = !walk({"capabilities", "textDocument", "diagnostic"})->is_null();
  out.diagnosticRefreshSupport = *walk({"capabilities", "workspace", "diagnostics", "refreshSupport"}) == true;
  out.watchedFilesDynamicRegistration =
      *walk({"capabilities", "workspace", "didChangeWatchedFiles", "dynamicRegistration"}) == true;
  if (const Json* folders = walk({"workspaceFolders"}); folders->is_array())
    for (const auto& folder : *folders)
      if (folder.is_object() && folder.contains("uri") && folder["uri"].is_string())
        out.workspaceFolderUris.push_back(folder["uri"].get<std::string>());
  if (const Json* root = walk({"rootUri"}); root->is_string()) out.rootUri = root->get<std::string>();
}

void from_json(const Field& in, DidOpenTextDocumentParams& out) {
  Field doc = in["textDocument"];
  doc.object();
  out.uri = doc["uri"].string();
  out.text = doc["text"].string();
  out.version = doc["version"].integerOr(0);
}

void from_json(const Field& in, DidChangeTextDocumentParams& out) {
  Field doc = in["textDocument"];
  doc.object();
  out.uri = doc["uri"].string();
  out.version = doc["version"].integerOr(0);
  Field changes = in["contentChanges"];
  out.contentChanges.reserve(changes.size());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    Field change = changes.at(i);
    TextDocumentContentChangeEvent event;
    event.text = change["text"].string();
    if (Field range = change["range"]; range.json().is_object()) from_json(range, event.range.emplace());
    out.contentChanges.push_back(std::move(event));
  }
}

void from_json(const Field& in, DidCloseTextDocumentParams& out) { from_json(in["textDocument"], out.textDocument); }

void from_json(const Field& in, DidChangeWatchedFilesParams& out) {
  Field changes = in["changes"];
  for (std::size_t i = 0; i < changes.size(); ++i) out.uris.push_back(changes.at(i)["uri"].string());
}

void from_json(const Field& in, DocumentDiagnosticParams& out) { from_json(in["textDocument"], out.textDocument); }

void from_json(const Field& in, ReferenceParams& out) {
  from_json(in["textDocument"], out.textDocument);
  from_json(in["position"], out.position);
  out.includeDeclaration = in["context"]["includeDeclaration"].booleanOr(true);
}

void from_json(const Field& in, RenameParams& out) {
  from_json(in["textDocument"], out.textDocument);
  from_json(in["position"], out.position);
  out.newName = in["newName"].string();
}

void from_json(const Field& in, WorkspaceSymbolParams& out) { out.query = in["query"].stringOr({}); }

void from_json(const Field& in, SemanticTokensDeltaParams& out) {
  from_json(in["textDocument"], out.textDocument);
  out.previousResultId = in["previousResultId"].stringOr({});
}

void from_json(const Field& in, SelectionRangeParams& out) {
  from_json(in["textDocument"], out.textDocument);
  Field positions = in["positions"];
  for (std::size_t i = 0; i < positions.size(); ++i) from_json(positions.at(i), out.positions.emplace_back());
}

void from_json(const Field& in, CodeActionParams& out) {
  from_json(in["textDocument"], out.textDocument);
  from_json(in["range"], out.range);
  const Json& only = in["context"]["only"].json();
  if (only.is_array()) {
    out.only.emplace();
    for (const auto& kind : only) out.only->push_back(kind.is_string() ? kind.get<std::string>() : std::string());
  }
}

void from_json(const Field& in, DocumentFormattingParams& out) {
  from_json(in["textDocument"], out.textDocument);
  if (Field range = in["range"]; range.present()) from_json(range, out.range.emplace());
}

void from_json(const Field& in, InlayHintParams& out) {
  from_json(in["textDocument"], out.textDocument);
  from_json(in["range"], out.range);
}

void from_json(const Field& in, AttributesParams& out) { from_json(in["textDocument"], out.textDocument); }

void from_json(const Field& in, PreviewParams& out) {
  from_json(in["textDocument"], out.textDocument);
  if (Field values = in["values"]; values.present())
    for (const auto& [name, value] : values.object().items()) {
      if (value.is_boolean()) out.values.emplace_back(name, value.get<bool>());
      else if (value.is_number()) out.values.emplace_back(name, value.get<double>());
      else if (value.is_string()) out.values.emplace_back(name, value.get<std::string>());
      else values[name.c_str()].fail("must be a number, a boolean or an enum value's name");
    }
  Field seed = in["seed"];
  double s = seed.number();
  if (!(s >= 0 && s < 4294967296.0)) seed.fail("must be a whole number in [0, 2^32)");
  out.seed = static_cast<std::uint32_t>(s);
  if (Field color = in["primaryColor"]; color.present()) out.primaryColor = color.string();
  if (Field color = in["secondaryColor"]; color.present()) out.secondaryColor = color.string();
  if (Field original = in["originalColors"]; original.present()) out.originalColors = original.boolean();
}

// --- The server's mcl/* answers, read back (the shared samples' round trip) ------------------

void from_json(const Field& in, Diagnostic& out) {
  from_json(in["range"], out.range);
  out.severity = static_cast<int>(in["severity"].integerOr(1));
  if (Field code = in["code"]; code.present())
    out.code = code.json().is_number() ? std::to_string(code.integer()) : code.string();
  out.source = in["source"].stringOr({});
  out.message = in["message"].string();
  if (Field related = in["relatedInformation"]; related.present())
    for (std::size_t i = 0; i < related.size(); ++i) {
      DiagnosticRelatedInformation info;
      info.location.uri = related.at(i)["location"]["uri"].string();
      from_json(related.at(i)["location"]["range"], info.location.range);
      info.message = related.at(i)["message"].string();
      out.relatedInformation.push_back(std::move(info));
    }
  if (Field tags = in["tags"]; tags.present())
    for (std::size_t i = 0; i < tags.size(); ++i) out.tags.push_back(static_cast<int>(tags.at(i).integer()));
}

namespace {
std::optional<std::string> optionalString(const Field& f) {
  if (!f.present()) return std::nullopt;
  return f.string();
}
std::optional<Range> optionalRange(const Field& f) {
  if (!f.present()) return std::nullopt;
  Range r;
  from_json(f, r);
  return r;
}
}  // namespace

void from_json(const Field& in, AttributeInfo& out) {
  out.name = in["name"].string();
  out.type = in["type"].string();
  if (Field min = in["min"]; min.present()) out.min = min.number();
  if (Field max = in["max"]; max.present()) out.max = max.number();
  if (Field values = in["values"]; values.present()) {
    out.values.emplace();
    for (std::size_t i = 0; i < values.size(); ++i) out.values->push_back(values.at(i).string());
  }
  Field def = in["default"];
  if (def.json().is_boolean()) out.defaultValue = def.boolean();
  else if (def.json().is_string()) out.defaultValue = def.string();
  else out.defaultValue = def.number();
  out.origin = in["origin"].string();
  out.group = in["group"].string();
  out.doc = optionalString(in["doc"]);
}

void from_json(const Field& in, AttributesResult& out) {
  Field attributes = in["attributes"];
  for (std::size_t i = 0; i < attributes.size(); ++i) from_json(attributes.at(i), out.attributes.emplace_back());
  if (Field diagnostics = in["diagnostics"]; diagnostics.present())
    for (std::size_t i = 0; i < diagnostics.size(); ++i) from_json(diagnostics.at(i), out.diagnostics.emplace_back());
}

void from_json(const Field& in, PreviewNode& out) {
  out.node = static_cast<std::uint32_t>(in["node"].integer());
  out.name = in["name"].string();
  out.rule = in["rule"].string();
  from_json(in["range"], out.range);
  from_json(in["ruleRange"], out.ruleRange);
  out.uri = optionalString(in["uri"]);
}

void from_json(const Field& in, PreviewContainer& out) {
  for (std::size_t i = 0; i < 3; ++i) {
    out.min[i] = static_cast<float>(in["min"].at(i).number());
    out.max[i] = static_cast<float>(in["max"].at(i).number());
  }
  out.rule = in["rule"].string();
  out.depth = static_cast<std::uint32_t>(in["depth"].integer());
  out.range = optionalRange(in["range"]);
  out.uri = optionalString(in["uri"]);
}

void from_json(const Field& in, PreviewError& out) {
  out.message = in["message"].string();
  from_json(in["range"], out.range);
  out.uri = optionalString(in["uri"]);
}

void from_json(const Field& in, PreviewResult& out) {
  out.glb = optionalString(in["glb"]);
  Field nodes = in["nodes"];
  for (std::size_t i = 0; i < nodes.size(); ++i) from_json(nodes.at(i), out.nodes.emplace_back());
  if (Field containers = in["containers"]; containers.present()) {
    out.containers.emplace();
    for (std::size_t i = 0; i < containers.size(); ++i) from_json(containers.at(i), out.containers->emplace_back());
  }
  if (Field error = in["error"]; error.present()) from_json(error, out.error.emplace());
}

}  // namespace mcl::lsp::protocol
