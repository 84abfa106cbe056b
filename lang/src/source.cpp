#include "mcl/lang/source.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include <vector>

namespace mcl {

LineIndex::LineIndex(std::string_view text) : text_(text) {
  lineStarts_.reserve(text.size() / 32 + 1);
  lineStarts_.push_back(0);
  // memchr finds the next line break many bytes at a time.
  const char* begin = text.data();
  const char* end = begin + text.size();
  for (const char* at = begin; at < end;) {
    const void* found = std::memchr(at, '\n', static_cast<std::size_t>(end - at));
    if (!found) break;
    at = static_cast<const char*>(found) + 1;
    lineStarts_.push_back(static_cast<std::uint32_t>(at - begin));
  }
}

std::uint32_t LineIndex::lineStart(std::uint32_t line) const {
  if (lineStarts_.empty()) return 0;
  if (line >= lineStarts_.size()) return static_cast<std::uint32_t>(text_.size());
  return lineStarts_[line];
}

std::uint32_t LineIndex::lineEnd(std::uint32_t line) const {
  if (lineStarts_.empty()) return 0;
  std::uint32_t end = line + 1 < lineStarts_.size() ? lineStarts_[line + 1] - 1
                                                    : static_cast<std::uint32_t>(text_.size());
  if (end > lineStart(line) && text_[end - 1] == '\r') --end;
  return std::max(end, lineStart(line));
}

namespace {
// Length in bytes of the UTF-8 sequence starting with `lead` (1 for invalid lead bytes, so that
// broken text still advances one byte per column).
std::uint32_t utf8Length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead >> 5) == 0x6) return 2;
  if ((lead >> 4) == 0xE) return 3;
  if ((lead >> 3) == 0x1E) return 4;
  return 1;
}
}  // namespace

LineColumn LineIndex::toLineColumn(std::uint32_t offset, ColumnUnit unit) const {
  if (lineStarts_.empty()) return {};
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  std::uint32_t line = static_cast<std::uint32_t>(it - lineStarts_.begin()) - 1;
  std::uint32_t start = lineStarts_[line];
  if (unit == ColumnUnit::Utf8Bytes) return {line, offset - start};
  std::uint32_t column = 0;
  for (std::uint32_t i = start; i < offset;) {
    std::uint32_t len = utf8Length(static_cast<unsigned char>(text_[i]));
    column += len == 4 ? 2 : 1;  // astral characters are surrogate pairs in UTF-16
    i += len;
  }
  return {line, column};
}

std::uint32_t LineIndex::toOffset(LineColumn position, ColumnUnit unit) const {
  if (lineStarts_.empty()) return 0;
  if (position.line >= lineStarts_.size()) return static_cast<std::uint32_t>(text_.size());
  std::uint32_t start = lineStarts_[position.line];
  std::uint32_t end = lineEnd(position.line);
  if (unit == ColumnUnit::Utf8Bytes) return std::min(start + position.column, end);
  std::uint32_t column = 0, i = start;
  while (i < end && column < position.column) {
    std::uint32_t len = utf8Length(static_cast<unsigned char>(text_[i]));
    column += len == 4 ? 2 : 1;
    i = std::min(i + len, end);
  }
  return i;
}

std::optional<std::string> FileSystemLoader::read(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  // Never more than the limit and one byte: enough to tell the file is too large.
  const std::size_t wanted = std::min<std::size_t>(static_cast<std::size_t>(info.st_size), maxBytes_) + 1;
  std::string text(wanted, '\0');
  in.read(text.data(), static_cast<std::streamsize>(wanted));
  text.resize(static_cast<std::size_t>(in.gcount()));
  // A file that grew after stat(): read on, up to the same bound.
  while (in && text.size() <= maxBytes_) {
    char chunk[4096];
    in.read(chunk, std::min<std::streamsize>(sizeof chunk, static_cast<std::streamsize>(maxBytes_ + 1 - text.size())));
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  return text;
}

std::string normalizePath(const std::string& path) {
  std::string absolute = path;
  if (absolute.empty() || absolute[0] != '/') {
    char cwd[4096];
    if (::getcwd(cwd, sizeof cwd)) absolute = std::string(cwd) + "/" + path;
  }
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= absolute.size()) {
    std::size_t j = absolute.find('/', i);
    if (j == std::string::npos) j = absolute.size();
    std::string part = absolute.substr(i, j - i);
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    i = j + 1;
  }
  std::string out;
  for (const auto& part : parts) out += "/" + part;
  return out.empty() ? "/" : out;
}

std::string directoryOf(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string resolveRelative(const std::string& fromFile, const std::string& relative) {
  if (!relative.empty() && relative[0] == '/') return normalizePath(relative);
  return normalizePath(directoryOf(fromFile) + "/" + relative);
}

std::string percentEncodePath(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' || c == '-' ||
                 c == '_' || c == '.' || c == '~';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

namespace {

// The umask, read without setting it: umask() can only be read by changing it, for every thread
// at once. Read per call (it is cheap next to an fsync) so that a changed umask is honoured.
mode_t processUmask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  return 022;
}

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error, bool durable) {
  std::string temp = path + ".tmp-XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) {
    error = "cannot create a temporary file next to '" + path + "': " + std::strerror(errno);
    return false;
  }
  // mkstemp makes the file 0600; a new file gets what open(…, 0666) would give it.
  struct stat original {};
  ::fchmod(fd, ::stat(path.c_str(), &original) == 0 ? original.st_mode & 07777 : 0666 & ~processUmask());
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "cannot write '" + std::string(name.data()) + "': " + std::strerror(errno);
      ::close(fd);
      ::unlink(name.data());
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  bool synced = !durable || ::fsync(fd) == 0;
  if (::close(fd) != 0 || !synced) {
    error = "cannot write '" + std::string(name.data()) + "': " + std::strerror(errno);
    ::unlink(name.data());
    return false;
  }
  if (::rename(name.data(), path.c_str()) != 0) {
    error = "cannot replace '" + path + "': " + std::strerror(errno);
    ::unlink(name.data());
    return false;
  }
  return true;
}

}  // namespace mcl
