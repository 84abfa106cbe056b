// The method table: every LSP method name bound to its typed handler on LanguageServer.
#pragma once
#include "mcl/lsp/language_server.h"
#include "mcl/lsp/protocol/dispatcher.h"

namespace mcl::lsp::protocol {

void bindMethods(Dispatcher& dispatcher, LanguageServer& server);

}  // namespace mcl::lsp::protocol
