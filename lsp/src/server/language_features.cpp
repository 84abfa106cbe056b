// The typed server: editing features (completion, signature help, semantic tokens, folding,
// selection, code actions, formatting, inlay hints) and mcl/attributes.
#include <algorithm>

#include "mcl/lsp/language_server.h"
#include "preview_service.h"
#include "server_enums.h"

namespace mcl::lsp {

using namespace protocol;

protocol::CompletionList LanguageServer::completion(const TextDocumentPositionParams& params) {
  std::string path = pathOf(params.textDocument);
  lsp::CompletionList list = workspace_.complete(path, toLineColumn(params.position));
  protocol::CompletionList out;
  out.isIncomplete = list.incomplete;
  out.items.reserve(list.items.size());
  std::optional<Range> replace;
  if (list.replace) replace = rangeOf(*list.replace);
  for (auto& item : list.items) {
    CompletionItem& j = out.items.emplace_back();
    j.kind = completionKindNumber(item.kind);
    j.detail = std::move(item.detail);
    j.documentation = std::move(item.documentation);
    std::string insert = item.insertText.empty() ? item.label : std::move(item.insertText);
    if (replace) j.textEdit = TextEdit{*replace, std::move(insert)};
    else j.insertText = std::move(insert);
    j.insertTextFormat = item.snippet ? 2 : 1;
    if (item.snippet) j.filterText = item.label.substr(0, item.label.find('('));
    j.label = std::move(item.label);
  }
  return out;
}

std::optional<SignatureHelp> LanguageServer::signatureHelp(const TextDocumentPositionParams& params) {
  std::string path = pathOf(params.textDocument);
  auto help = workspace_.signatureHelp(path, toLineColumn(params.position));
  if (!help) return std::nullopt;
  SignatureHelp out;
  for (const auto& s : help->signatures) out.signatures.push_back({s.label, s.documentation, s.parameters});
  out.activeSignature = help->activeSignature;
  out.activeParameter = help->activeParameter;
  return out;
}

std::vector<std::uint32_t> LanguageServer::encodeTokens(const std::string& path) {
  std::vector<std::uint32_t> data;
  std::uint32_t line = 0, column = 0;
  for (const auto& t : workspace_.semanticTokens(path)) {
    std::uint32_t deltaLine = t.line - line;
    std::uint32_t deltaColumn = deltaLine == 0 ? t.column - column : t.column;
    data.insert(data.end(), {deltaLine, deltaColumn, t.length, static_cast<std::uint32_t>(t.type), t.modifiers});
    line = t.line;
    column = t.column;
  }
  return data;
}

SemanticTokens LanguageServer::semanticTokensFull(const DocumentDiagnosticParams& params) {
  std::string path = pathOf(params.textDocument);
  TokenState& state = tokens_[path];
  state.data = encodeTokens(path);
  state.resultId = std::to_string(++nextResultId_);
  return {state.resultId, state.data};
}

SemanticTokensDeltaResult LanguageServer::semanticTokensDelta(const SemanticTokensDeltaParams& params) {
  std::string path = pathOf(params.textDocument);
  TokenState& state = tokens_[path];
  std::vector<std::uint32_t> data = encodeTokens(path);
  bool known = !state.resultId.empty() && state.resultId == params.previousResultId;
  std::vector<std::uint32_t> old = std::move(state.data);
  state.data = data;
  state.resultId = std::to_string(++nextResultId_);
  if (!known) return SemanticTokens{state.resultId, std::move(data)};
  // One edit: the part between the common prefix and the common suffix.
  std::size_t prefix = 0;
  while (prefix < old.size() && prefix < data.size() && old[prefix] == data[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < old.size() - prefix && suffix < data.size() - prefix &&
         old[old.size() - 1 - suffix] == data[data.size() - 1 - suffix])
    ++suffix;
  SemanticTokensDelta delta{state.resultId, {}};
  if (prefix != old.size() || prefix != data.size())
    delta.edits.push_back({static_cast<std::uint32_t>(prefix), static_cast<std::uint32_t>(old.size() - prefix - suffix),
                           std::vector<std::uint32_t>(data.begin() + static_cast<std::ptrdiff_t>(prefix),
                                                      data.end() - static_cast<std::ptrdiff_t>(suffix))});
  return delta;
}

std::vector<FoldingRange> LanguageServer::foldingRange(const DocumentDiagnosticParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<FoldingRange> out;
  for (const auto& f : workspace_.foldingRanges(path)) out.push_back({f.startLine, f.endLine, f.comment});
  return out;
}

std::vector<SelectionRange> LanguageServer::selectionRange(const SelectionRangeParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<SelectionRange> out;
  for (const auto& position : params.positions) {
    SelectionRange& chain = out.emplace_back();
    for (const auto& span : workspace_.selectionChain(path, toLineColumn(position))) chain.chain.push_back(rangeOf(span));
    if (chain.chain.empty()) chain.chain.push_back({position, position});
  }
  return out;
}

std::vector<CodeAction> LanguageServer::codeAction(const CodeActionParams& params) {
  std::string path = pathOf(params.textDocument);
  bool wantFixAll = true, wantQuickFix = true;
  if (params.only) {
    wantFixAll = wantQuickFix = false;
    for (const auto& k : *params.only) {
      if (k == "quickfix") wantQuickFix = true;
      if (k == "source" || k == "source.fixAll" || k == "source.fixAll.mcl") wantFixAll = true;
    }
  }
  std::vector<CodeAction> out;
  for (const auto& action : workspace_.codeActions(path, toLineColumn(params.range.start), toLineColumn(params.range.end), wantFixAll)) {
    if (!action.fixAll && !wantQuickFix) continue;
    out.push_back({action.title, action.fixAll ? "source.fixAll.mcl" : "quickfix", workspaceEditOf(action.edits),
                   diagnosticsOf(action.diagnostics), action.preferred});
  }
  return out;
}

std::vector<TextEdit> LanguageServer::formatting(const DocumentFormattingParams& params) {
  std::string path = pathOf(params.textDocument);
  std::optional<std::pair<LineColumn, LineColumn>> range;
  if (params.range) range = std::make_pair(toLineColumn(params.range->start), toLineColumn(params.range->end));
  std::vector<TextEdit> out;
  for (const auto& e : workspace_.format(path, range)) out.push_back({rangeOf(e.span), e.newText});
  return out;
}

std::vector<InlayHint> LanguageServer::inlayHint(const InlayHintParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<InlayHint> out;
  for (const auto& h : workspace_.inlayHints(path, toLineColumn(params.range.start), toLineColumn(params.range.end)))
    out.push_back({toPosition(h.position), h.label});
  return out;
}

AttributesResult LanguageServer::attributes(const AttributesParams& params) {
  std::string path = openPathOf(params.textDocument);
  AttributesResult out;
  for (const auto& a : workspace_.attributes(path)) {
    AttributeInfo& info = out.attributes.emplace_back();
    info.name = a.name;
    info.type = ast::attrTypeName(a.type);
    info.origin = attrOriginName(a.origin);
    info.group = a.group;
    if (a.hasRange) {
      info.min = a.min;
      info.max = a.max;
    }
    if (a.type == ast::AttrType::Enum) {
      // The panel offers the values by name and sends the chosen name back (docs/vscode.md).
      info.values = a.enumValues;
      info.min = info.max = std::nullopt;
      const auto at = static_cast<std::size_t>(a.defaultValue);
      info.defaultValue = at < a.enumValues.size() ? a.enumValues[at] : std::string();
    } else if (a.type == ast::AttrType::Bool) {
      info.defaultValue = a.defaultValue != 0;
    } else {
      info.defaultValue = a.defaultValue;
    }
    if (!a.doc.empty()) info.doc = a.doc;
  }
  out.diagnostics = diagnosticsOf(workspace_.programDiagnostics(path));
  return out;
}

PreviewResult LanguageServer::preview(const PreviewParams& params) {
  std::string path = openPathOf(params.textDocument);
  return previewOf(*workspace_.program(path), path, workspace_.columnUnit(), preview_, previewRequestOf(params),
                   [this](const std::string& p) { return uriOf(p); });
}

}  // namespace mcl::lsp
