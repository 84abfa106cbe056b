#include "mcl/lsp/message_reader.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace mcl::lsp {
namespace {

constexpr std::string_view kLengthHeader = "content-length:";

std::string lowerCase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trimmed(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && (text[b] == ' ' || text[b] == '\t')) ++b;
  while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t')) --e;
  return std::string(text.substr(b, e - b));
}

// Shows a few bytes of rejected input in a message without flooding the log.
std::string excerpt(std::string_view text) {
  std::string out;
  for (char c : text.substr(0, 40)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (text.size() > 40) out += "...";
  return out;
}

}  // namespace

MessageReader::MessageReader(std::istream& in, ReaderLimits limits) : in_(in), limits_(limits) {}

MessageReader::LineStatus MessageReader::readLine(std::string& line) {
  line.clear();
  bool tooLong = false;
  std::streambuf* buf = in_.rdbuf();
  for (;;) {
    int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      if (line.empty() && !tooLong) return LineStatus::End;
      return LineStatus::End;  // a header line cut off by the end of input is never usable
    }
    if (c == '\n') break;
    if (line.size() < limits_.maxHeaderBytes)
      line += static_cast<char>(c);
    else
      tooLong = true;  // keep consuming up to the newline so that reading can resynchronise
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return tooLong ? LineStatus::TooLong : LineStatus::Ok;
}

ReadOutcome MessageReader::next() {
  if (!pending_.empty()) {
    ReadOutcome out = std::move(pending_.front());
    pending_.pop_front();
    return out;
  }
  if (ended_) return {};
  ReadOutcome out = readOne();
  if (!pending_.empty()) {
    // Problems found on the way come first, in the order they happened.
    pending_.push_back(std::move(out));
    out = std::move(pending_.front());
    pending_.pop_front();
  }
  if (out.kind == ReadOutcome::Kind::EndOfStream) ended_ = true;
  return out;
}

ReadOutcome MessageReader::readOne() {
  auto problem = [](ReadOutcome::Kind kind, std::string text) {
    ReadOutcome o;
    o.kind = kind;
    o.problem = std::move(text);
    return o;
  };
  for (;;) {
    // One header block: lines up to an empty line.
    std::string line;
    bool sawHeader = false;
    bool blockBroken = false;
    std::string blockProblem;
    long long contentLength = -1;
    std::size_t headerBytes = 0;
    for (;;) {
      LineStatus status = readLine(line);
      if (status == LineStatus::End) {
        if (!sawHeader && line.empty()) return {};
        return problem(ReadOutcome::Kind::EndOfStream, "input ended inside a message header");
      }
      if (status == LineStatus::TooLong) {
        sawHeader = true;
        blockBroken = true;
        blockProblem = "header line longer than " + std::to_string(limits_.maxHeaderBytes) + " bytes";
        continue;
      }
      if (line.empty()) {
        if (!sawHeader) continue;  // stray blank lines between messages are harmless
        break;
      }
      sawHeader = true;
      headerBytes += line.size() + 2;
      if (headerBytes > limits_.maxHeaderBytes) {
        blockBroken = true;
        blockProblem = "header block longer than " + std::to_string(limits_.maxHeaderBytes) + " bytes";
        continue;
      }
      std::string lower = lowerCase(line);
      std::size_t at = lower.find(kLengthHeader);
      if (at != std::string::npos && at > 0) {
        // Garbage before a real header: report it, then use the header that follows it.
        pending_.push_back(problem(ReadOutcome::Kind::Malformed,
                                   "skipped bytes before a header: \"" + excerpt(line.substr(0, at)) + "\""));
        line.erase(0, at);
        lower.erase(0, at);
      }
      std::size_t colon = line.find(':');
      if (colon == std::string::npos) {
        blockBroken = true;
        blockProblem = "malformed header line \"" + excerpt(line) + "\"";
        continue;
      }
      if (lower.compare(0, kLengthHeader.size(), kLengthHeader) == 0) {
        std::string value = trimmed(std::string_view(line).substr(colon + 1));
        bool digits = !value.empty() && value.size() <= 18 &&
                      std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits) {
          blockBroken = true;
          blockProblem = "Content-Length is not a number: \"" + excerpt(value) + "\"";
          contentLength = -1;
          continue;
        }
        contentLength = std::stoll(value);
      }
      // Other headers (Content-Type) are accepted and ignored.
    }
    if (contentLength < 0) {
      // Without a usable length the body cannot be found; whatever follows is read as headers
      // again, so a client that sends a good message next is served.
      return problem(ReadOutcome::Kind::Malformed,
                     blockBroken ? blockProblem : "header block without Content-Length");
    }
    if (blockBroken) pending_.push_back(problem(ReadOutcome::Kind::Malformed, blockProblem));
    auto length = static_cast<unsigned long long>(contentLength);
    if (length > limits_.maxMessageBytes) {
      std::vector<char> sink(64 * 1024);
      unsigned long long left = length;
      while (left > 0) {
        auto chunk = static_cast<std::streamsize>(std::min<unsigned long long>(left, sink.size()));
        in_.read(sink.data(), chunk);
        if (in_.gcount() <= 0) break;
        left -= static_cast<unsigned long long>(in_.gcount());
      }
      return problem(ReadOutcome::Kind::TooLarge, "message of " + std::to_string(length) +
                                                      " bytes exceeds the limit of " +
                                                      std::to_string(limits_.maxMessageBytes) + " bytes");
    }
    ReadOutcome out;
    out.kind = ReadOutcome::Kind::Message;
    out.body.resize(length);
    in_.read(out.body.data(), static_cast<std::streamsize>(length));
    if (static_cast<unsigned long long>(in_.gcount()) != length) {
      return problem(ReadOutcome::Kind::EndOfStream,
                     "input ended after " + std::to_string(in_.gcount()) + " of " + std::to_string(length) +
                         " body bytes");
    }
    return out;
  }
}

void writeMessage(std::ostream& out, const std::string& body) {
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace mcl::lsp
