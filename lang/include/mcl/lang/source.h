// Source text, byte ranges and the line index. Positions inside `lang` are byte offsets; line and
// column (UTF-8 bytes or UTF-16 code units) are derived only where a human or a protocol needs them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mcl {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = ~FileId{0};

// Half-open byte range [begin, end) in one file.
struct TextRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool contains(std::uint32_t offset) const { return begin <= offset && offset < end; }
  // Like contains() but also true at the end, where an editor cursor sits after a name.
  bool touches(std::uint32_t offset) const { return begin <= offset && offset <= end; }
  std::uint32_t size() const { return end - begin; }
  bool operator==(const TextRange& o) const { return begin == o.begin && end == o.end; }
  bool operator!=(const TextRange& o) const { return !(*this == o); }
};

struct SourceLocation {
  FileId file = kNoFile;
  TextRange range;
  bool operator==(const SourceLocation& o) const { return file == o.file && range == o.range; }
};

// 0-based line and column. `column` counts UTF-8 bytes or UTF-16 code units, as asked.
struct LineColumn {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

enum class ColumnUnit { Utf8Bytes, Utf16CodeUnits };

class LineIndex {
 public:
  LineIndex() = default;
  explicit LineIndex(std::string_view text);
  std::uint32_t lineCount() const { return static_cast<std::uint32_t>(lineStarts_.size()); }
  std::uint32_t lineStart(std::uint32_t line) const;
  // Offset one past the last character of `line`, before its line break.
  std::uint32_t lineEnd(std::uint32_t line) const;
  LineColumn toLineColumn(std::uint32_t offset, ColumnUnit unit) const;
  // Out-of-range lines and columns are clamped, never an error: editors send stale positions.
  std::uint32_t toOffset(LineColumn position, ColumnUnit unit) const;

 private:
  std::string_view text_;
  std::vector<std::uint32_t> lineStarts_;
};

// One loaded text with its path (as the user named it, made absolute and normal) and line index.
struct SourceFile {
  FileId id = kNoFile;
  std::string path;
  std::string text;
  LineIndex lines;
  SourceFile(FileId fileId, std::string filePath, std::string fileText)
      : id(fileId), path(std::move(filePath)), text(std::move(fileText)), lines(text) {}
  SourceFile(const SourceFile&) = delete;
  SourceFile& operator=(const SourceFile&) = delete;
};

// Where the front end gets text from. An editor supplies unsaved buffers; the CLIs read the disk.
class SourceLoader {
 public:
  virtual ~SourceLoader() = default;
  // Text of the file at `path`, or nullopt when it does not exist or cannot be read.
  virtual std::optional<std::string> read(const std::string& path) = 0;
};

// The largest rule file the front end reads (16 MiB): byte offsets are 32-bit, and no rule file
// written by hand comes near it.
inline constexpr std::size_t kMaxSourceBytes = 16u << 20;

class FileSystemLoader final : public SourceLoader {
 public:
  // Reads at most `maxBytes` + 1 bytes of a file, so that a larger one is recognised as too
  // large (the analysis reports it, MCL020) without being read whole.
  explicit FileSystemLoader(std::size_t maxBytes = kMaxSourceBytes) : maxBytes_(maxBytes) {}
  std::optional<std::string> read(const std::string& path) override;

 private:
  std::size_t maxBytes_;
};

// Path helpers shared by every tool so that all resolve `model` and `include` paths alike.
std::string normalizePath(const std::string& path);
std::string directoryOf(const std::string& path);
// `relative` resolved against the folder of `fromFile`; absolute paths are kept.
std::string resolveRelative(const std::string& fromFile, const std::string& relative);
// Percent-encodes a path for the path part of a URI (file URIs in SARIF and LSP).
std::string percentEncodePath(const std::string& path);

// Writes `bytes` to `path` so that a reader never sees half a file: a temporary made by mkstemp
// beside the target (never written through a planted file or link), then rename. An existing
// file's permissions are kept. `durable` also flushes the data to disk before the rename (for
// files the user wrote; outputs that can be made again skip it). False with `error` set on
// failure; the old file is then untouched and no temporary is left.
bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error, bool durable = true);

}  // namespace mcl
