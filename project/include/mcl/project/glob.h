// Path globs for command-line arguments and the configuration's "ignore" list.
#pragma once
#include <string_view>

namespace mcl::project {

// Matches `path` (segments separated by '/') against `pattern`: `*` and `?` stay within one
// segment, `[abc]`/`[a-z]`/`[!abc]` match one character, and a `**` segment matches any number
// of segments (also none).
bool globMatch(std::string_view pattern, std::string_view path);

bool hasGlobCharacters(std::string_view text);

}  // namespace mcl::project
