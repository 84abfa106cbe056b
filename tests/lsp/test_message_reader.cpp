#include <catch2/catch.hpp>

#include <sstream>

#include "mcl/lsp/message_reader.h"

using mcl::lsp::MessageReader;
using mcl::lsp::ReaderLimits;
using Kind = mcl::lsp::ReadOutcome::Kind;

namespace {
std::string frame(const std::string& body) { return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body; }
}  // namespace

TEST_CASE("reader splits consecutive framed messages", "[lsp][reader]") {
  std::istringstream in(frame("{\"a\":1}") + frame("{}") + "Content-Type: application/vscode-jsonrpc; charset=utf-8\r\n" +
                        frame("[]"));
  MessageReader reader(in);
  auto first = reader.next();
  REQUIRE(first.kind == Kind::Message);
  CHECK(first.body == "{\"a\":1}");
  CHECK(reader.next().body == "{}");
  auto third = reader.next();
  REQUIRE(third.kind == Kind::Message);
  CHECK(third.body == "[]");
  CHECK(reader.next().kind == Kind::EndOfStream);
  CHECK(reader.next().kind == Kind::EndOfStream);  // stays at the end
}

TEST_CASE("reader accepts bare newlines and any header case", "[lsp][reader]") {
  std::istringstream in("content-length: 2\n\n{}");
  MessageReader reader(in);
  auto m = reader.next();
  REQUIRE(m.kind == Kind::Message);
  CHECK(m.body == "{}");
}

TEST_CASE("reader recovers from garbage between messages", "[lsp][reader]") {
  std::istringstream in("garbage\x01\x02 bytes\r\n\r\n" + frame("{\"ok\":1}") + "xyz" + frame("{\"ok\":2}"));
  MessageReader reader(in);
  auto bad = reader.next();
  CHECK(bad.kind == Kind::Malformed);
  CHECK_FALSE(bad.problem.empty());
  auto good = reader.next();
  REQUIRE(good.kind == Kind::Message);
  CHECK(good.body == "{\"ok\":1}");
  // Garbage glued to the next header is reported, then the header is used.
  auto skipped = reader.next();
  CHECK(skipped.kind == Kind::Malformed);
  CHECK(skipped.problem.find("xyz") != std::string::npos);
  auto second = reader.next();
  REQUIRE(second.kind == Kind::Message);
  CHECK(second.body == "{\"ok\":2}");
}

TEST_CASE("reader rejects a non-numeric Content-Length and keeps reading", "[lsp][reader]") {
  std::istringstream in("Content-Length: 12abc\r\n\r\n" + frame("{}"));
  MessageReader reader(in);
  auto bad = reader.next();
  CHECK(bad.kind == Kind::Malformed);
  CHECK(bad.problem.find("Content-Length") != std::string::npos);
  CHECK(reader.next().body == "{}");
}

TEST_CASE("reader skips an oversized body without reading it into memory", "[lsp][reader]") {
  ReaderLimits limits;
  limits.maxMessageBytes = 16;
  std::string big(100, 'x');
  std::istringstream in(frame(big) + frame("{}"));
  MessageReader reader(in, limits);
  auto refused = reader.next();
  CHECK(refused.kind == Kind::TooLarge);
  CHECK(refused.problem.find("100") != std::string::npos);
  auto next = reader.next();
  REQUIRE(next.kind == Kind::Message);
  CHECK(next.body == "{}");
}

TEST_CASE("reader limits the header size", "[lsp][reader]") {
  ReaderLimits limits;
  limits.maxHeaderBytes = 64;
  std::istringstream in(std::string(10000, 'h') + "\r\n\r\n" + frame("{}"));
  MessageReader reader(in, limits);
  auto bad = reader.next();
  CHECK(bad.kind == Kind::Malformed);
  CHECK(bad.problem.find("longer") != std::string::npos);
  CHECK(reader.next().body == "{}");
}

TEST_CASE("reader reports a truncated body as the end of input", "[lsp][reader]") {
  std::istringstream in("Content-Length: 50\r\n\r\n{\"short\":");
  MessageReader reader(in);
  auto end = reader.next();
  CHECK(end.kind == Kind::EndOfStream);
  CHECK(end.problem.find("of 50") != std::string::npos);
}

TEST_CASE("reader survives random bytes", "[lsp][reader]") {
  std::uint32_t state = 12345;
  std::string noise;
  for (int i = 0; i < 200000; ++i) {
    state = state * 1664525u + 1013904223u;
    char c = static_cast<char>(state >> 24);
    if ((state & 0xff) < 8) noise += "\r\n";
    if ((state & 0xff) == 9) noise += "Content-Length: 3\r\n\r\n";
    noise += c;
  }
  std::istringstream in(noise + "\r\n\r\n" + frame("{\"last\":true}"));
  MessageReader reader(in);
  bool sawLast = false;
  for (int i = 0; i < 1000000; ++i) {
    auto outcome = reader.next();
    if (outcome.kind == Kind::EndOfStream) break;
    if (outcome.kind == Kind::Message && outcome.body == "{\"last\":true}") sawLast = true;
  }
  CHECK(sawLast);
}

TEST_CASE("writeMessage frames a body that the reader reads back", "[lsp][reader]") {
  std::ostringstream out;
  mcl::lsp::writeMessage(out, "{\"x\":\"\xc3\xa9\"}");
  std::istringstream in(out.str());
  MessageReader reader(in);
  CHECK(reader.next().body == "{\"x\":\"\xc3\xa9\"}");
}
