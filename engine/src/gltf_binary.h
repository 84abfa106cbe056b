// Internal to the engine: what the two glTF writers, the scene exporter (gltf_writer.cpp) and
// the part writer (part_writer.cpp), share: the enum values they write, the binary container
// (GLB) and base64 data: URIs.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace mcl::engine::gltf_binary {

inline constexpr std::uint32_t kArrayBuffer = 34962;
inline constexpr std::uint32_t kElementArrayBuffer = 34963;
inline constexpr std::uint32_t kUnsignedShort = 5123;
inline constexpr std::uint32_t kUnsignedInt = 5125;
inline constexpr std::uint32_t kFloat = 5126;
inline constexpr std::uint32_t kTriangles = 4;

inline constexpr std::string_view kOctetStreamDataUri = "data:application/octet-stream;base64,";

inline void padTo4(std::string& bytes, char fill) {
  while (bytes.size() % 4 != 0) bytes.push_back(fill);
}

// Adds `name` to the document's list `list` ("extensionsUsed", "extensionsRequired") once: the
// materials, the levels of detail and the compression each name what they use.
template <typename Json>
void addExtensionName(Json& document, const char* list, const std::string& name) {
  Json& names = document[list];
  if (!names.is_array()) names = Json::array();
  for (const auto& existing : names)
    if (existing == name) return;
  names.push_back(name);
}

inline void appendU32(std::string& out, std::uint32_t value) {
  const char bytes[4] = {static_cast<char>(value & 0xff), static_cast<char>((value >> 8) & 0xff),
                         static_cast<char>((value >> 16) & 0xff), static_cast<char>((value >> 24) & 0xff)};
  out.append(bytes, 4);
}

// Replaces `out` with a GLB file: the header, the JSON chunk (padded with spaces) and, when
// binLength > 0, a BIN chunk whose binLength bytes appendBin(out) appends (padded here with
// zeros). The caller appends the binary data itself so that it is copied only once.
template <typename AppendBin>
void writeGlbContainer(std::string json, std::size_t binLength, AppendBin&& appendBin, std::string& out) {
  padTo4(json, ' ');
  const std::size_t paddedBinLength = (binLength + 3) / 4 * 4;
  const std::size_t total = 12 + 8 + json.size() + (binLength > 0 ? 8 + paddedBinLength : 0);
  out.clear();
  out.reserve(total);
  out.append("glTF", 4);
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(json.size()));
  out.append("JSON", 4);
  out += json;
  if (binLength > 0) {
    appendU32(out, static_cast<std::uint32_t>(paddedBinLength));
    out.append("BIN\0", 4);
    std::forward<AppendBin>(appendBin)(out);
    padTo4(out, '\0');
  }
}

// Standard base64 with '=' padding, as a data: URI holds a buffer.
std::string base64(std::string_view bytes);

}  // namespace mcl::engine::gltf_binary
