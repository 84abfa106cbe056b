// file:// URIs ↔ absolute normal paths, as the protocol layer needs them.
#pragma once
#include <string>

namespace mcl::lsp {

// Non-file URIs (and file URIs that decode to a NUL byte) give an empty path.
std::string uriToPath(const std::string& uri);
std::string pathToUri(const std::string& path);

}  // namespace mcl::lsp
