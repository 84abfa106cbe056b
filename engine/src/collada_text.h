// Internal to the COLLADA loader: turning the raw bytes of a file into UTF-8 text that the XML reader can
// parse, and fast, allocation-free number parsing for the large arrays of a mesh.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mcl::engine::collada_detail {

// Normalises the file's encoding to UTF-8: `text` becomes the bytes without a UTF-8 byte order
// mark, or UTF-16 (LE or BE, with or without a mark) converted into `storage`. Returns an empty
// string on success, else why the bytes cannot be COLLADA text (a zip archive, a NUL byte,
// broken UTF-16).
std::string normaliseEncoding(std::string_view bytes, std::string& storage, std::string_view& text);

// Parses whitespace-separated numbers. On failure returns false and sets `badOffset` to the
// offset in `text` of the offending token.
bool parseFloatList(std::string_view text, std::vector<float>& out, std::size_t& badOffset, bool& notFinite);
bool parseIndexList(std::string_view text, std::vector<std::uint32_t>& out, std::size_t& badOffset);

}  // namespace mcl::engine::collada_detail
