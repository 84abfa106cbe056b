// Splits a byte stream into JSON-RPC message bodies framed by `Content-Length` headers
// (the LSP base protocol). Knows nothing of JSON: bodies are returned as raw text.
#pragma once
#include <cstddef>
#include <deque>
#include <istream>
#include <ostream>
#include <string>

namespace mcl::lsp {

struct ReaderLimits {
  std::size_t maxHeaderBytes = 8 * 1024;          // one header block, all lines together
  std::size_t maxMessageBytes = 64 * 1024 * 1024;  // one body
};

struct ReadOutcome {
  enum class Kind {
    Message,      // `body` holds one complete message
    Malformed,    // a header block that could not be used; `problem` says why; reading goes on
    TooLarge,     // a body over the limit was skipped; `problem` says how large
    EndOfStream,  // no more input (possibly in the middle of a message: `problem` then says so)
  };
  Kind kind = Kind::EndOfStream;
  std::string body;
  std::string problem;
};

class MessageReader {
 public:
  explicit MessageReader(std::istream& in, ReaderLimits limits = {});
  // Blocks until the next message, problem or the end of the stream. After EndOfStream it keeps
  // returning EndOfStream.
  ReadOutcome next();

 private:
  enum class LineStatus { Ok, TooLong, End };
  LineStatus readLine(std::string& line);
  ReadOutcome readOne();

  std::istream& in_;
  ReaderLimits limits_;
  std::deque<ReadOutcome> pending_;  // problems found while recovering, reported before the message
  bool ended_ = false;
};

// Writes one framed message. Not synchronised: callers serialise writes.
void writeMessage(std::ostream& out, const std::string& body);

}  // namespace mcl::lsp
