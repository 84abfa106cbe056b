// JSON-RPC and LSP error codes, and the exception a handler throws to answer with one. Free of
// JSON so that the typed server (language_server.h) can raise them.
#pragma once
#include <stdexcept>
#include <string>

namespace mcl::lsp {

namespace error_code {
inline constexpr int ParseError = -32700;
inline constexpr int InvalidRequest = -32600;
inline constexpr int MethodNotFound = -32601;
inline constexpr int InvalidParams = -32602;
inline constexpr int InternalError = -32603;
inline constexpr int ServerNotInitialized = -32002;
inline constexpr int RequestFailed = -32803;
inline constexpr int RequestCancelled = -32800;
}  // namespace error_code

// Thrown by a handler to answer its request with a specific error.
class RpcError : public std::runtime_error {
 public:
  RpcError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace mcl::lsp
