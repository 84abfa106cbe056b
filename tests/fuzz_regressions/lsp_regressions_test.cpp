// Regressions of the language server's stream handling.
#include <catch2/catch.hpp>

#include <chrono>
#include <sstream>
#include <string>
#include <thread>

#include "mcl/lsp/lsp_server.h"

using namespace mcl;

namespace {

std::string frame(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

}  // namespace

// runServer returns on `exit` while its detached reader thread keeps reading the stream. The
// reader used to call Dispatcher::cancel for every $/cancelRequest it saw, on a dispatcher that
// lived on runServer's finished stack; it now only queues the ids in the shared inbox.
TEST_CASE("runServer: cancel requests read after exit do not touch the finished server",
          "[lsp][regression][lsp-reader-after-exit]") {
  std::string input = frame(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{"capabilities":{}}})") +
                      frame(R"({"jsonrpc":"2.0","method":"exit"})");
  for (int i = 0; i < 20000; ++i)
    input += frame(R"({"jsonrpc":"2.0","method":"$/cancelRequest","params":{"id":)" + std::to_string(i) + "}}");
  // The stream outlives the reader thread, which may still be reading when runServer returns.
  // Never destroyed: the detached reader may still be reading it when the test program exits.
  static auto& in = *new std::istringstream;
  in.str(input);
  std::ostringstream out;
  lsp::Workspace workspace;
  CHECK(lsp::runServer(in, out, workspace) == 1);  // exit without shutdown
  // Give the reader time to reach the cancel requests that follow `exit`, and scribble over
  // the stack runServer used.
  volatile char scratch[64 * 1024];
  for (auto& c : scratch) c = 0x5a;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CHECK(scratch[0] == 0x5a);
}
