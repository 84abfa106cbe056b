// Internal to the engine: a quick parser for the JSON of glTF parts. nlohmann's parser was two
// fifths of the instructions of a check over .glb parts; this one builds the same document for
// the JSON that parts are made of and declines everything else (non-ASCII text, \u escapes,
// anything malformed), which the caller then hands to nlohmann, whose document and messages
// stay the reference.
#pragma once
#include <string_view>

#include <nlohmann/json.hpp>

namespace mcl::engine::gltf_detail {

// `text` parsed into `out` as nlohmann::ordered_json::parse would; false (and `out` unspecified)
// when the text is not in the subset read here or nests deeper than `maxDepth` arrays and objects.
bool parseJsonQuickly(std::string_view text, nlohmann::ordered_json& out, int maxDepth = 64);

}  // namespace mcl::engine::gltf_detail
