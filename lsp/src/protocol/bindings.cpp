// Method name → typed handler. Each entry reads its params with protocol/json.h, calls the
// handler and writes its result; params of the wrong shape are answered here, for every method
// alike, with InvalidParams naming the field.
#include "bindings.h"

#include "mcl/lsp/protocol/json.h"

namespace mcl::lsp::protocol {

namespace {

template <class T>
Json resultJson(const T& result) {
  return Json(result);
}
template <class T>
Json resultJson(const std::optional<T>& result) {
  return result ? Json(*result) : Json();
}
Json resultJson(std::nullptr_t) { return Json(); }

template <class Params>
Params paramsOf(const std::string& method, const Json& params) {
  try {
    return readParams<Params>(params);
  } catch (const ParamsError& e) {
    throw RpcError(error_code::InvalidParams, "invalid params for " + method + ": " + e.what());
  }
}

class Binder {
 public:
  Binder(Dispatcher& dispatcher, LanguageServer& server) : dispatcher_(dispatcher), server_(server) {}

  template <class Result, class Params>
  void request(const std::string& method, Result (LanguageServer::*handler)(const Params&)) {
    LanguageServer& server = server_;
    dispatcher_.onRequest(method, [&server, handler, method](const Json& params) {
      return resultJson((server.*handler)(paramsOf<Params>(method, params)));
    });
  }
  template <class Params>
  void notification(const std::string& method, void (LanguageServer::*handler)(const Params&)) {
    LanguageServer& server = server_;
    dispatcher_.onNotification(method, [&server, handler, method](const Json& params) {
      (server.*handler)(paramsOf<Params>(method, params));
    });
  }
  // Handlers that take their params over (the text of didOpen and didChange is not copied twice).
  template <class Params>
  void notification(const std::string& method, void (LanguageServer::*handler)(Params&&)) {
    LanguageServer& server = server_;
    dispatcher_.onNotification(method, [&server, handler, method](const Json& params) {
      (server.*handler)(paramsOf<Params>(method, params));
    });
  }

 private:
  Dispatcher& dispatcher_;
  LanguageServer& server_;
};

}  // namespace

void bindMethods(Dispatcher& dispatcher, LanguageServer& server) {
  using S = LanguageServer;
  Binder bind(dispatcher, server);
  bind.request("initialize", &S::initialize);
  bind.notification("initialized", &S::initialized);
  bind.request("shutdown", &S::shutdown);

  bind.notification("textDocument/didOpen", &S::didOpen);
  bind.notification("textDocument/didChange", &S::didChange);
  bind.notification("textDocument/didClose", &S::didClose);
  bind.notification("textDocument/didSave", &S::didSave);
  bind.notification("workspace/didChangeWatchedFiles", &S::didChangeWatchedFiles);
  bind.notification("workspace/didChangeConfiguration", &S::didChangeConfiguration);

  bind.request("textDocument/diagnostic", &S::diagnostic);
  bind.request("textDocument/hover", &S::hover);
  bind.request("textDocument/definition", &S::definition);
  bind.request("textDocument/references", &S::references);
  bind.request("textDocument/documentHighlight", &S::documentHighlight);
  bind.request("textDocument/prepareRename", &S::prepareRename);
  bind.request("textDocument/rename", &S::rename);
  bind.request("textDocument/completion", &S::completion);
  bind.request("textDocument/signatureHelp", &S::signatureHelp);
  bind.request("textDocument/documentSymbol", &S::documentSymbol);
  bind.request("workspace/symbol", &S::workspaceSymbol);
  bind.request("textDocument/semanticTokens/full", &S::semanticTokensFull);
  bind.request("textDocument/semanticTokens/full/delta", &S::semanticTokensDelta);
  bind.request("textDocument/foldingRange", &S::foldingRange);
  bind.request("textDocument/selectionRange", &S::selectionRange);
  bind.request("textDocument/codeAction", &S::codeAction);
  bind.request("textDocument/formatting", &S::formatting);
  bind.request("textDocument/rangeFormatting", &S::formatting);
  bind.request("textDocument/inlayHint", &S::inlayHint);
  bind.request("textDocument/documentLink", &S::documentLink);

  bind.request("mcl/attributes", &S::attributes);
  bind.request("mcl/preview", &S::preview);
}

}  // namespace mcl::lsp::protocol
