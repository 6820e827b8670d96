// Path globs for configuration (`per-file-ignores`, `include`, `exclude`), matched against
// '/'-separated relative paths.
#pragma once

#include <string_view>

namespace armlint {

// `*` matches within one path segment, `**` any number of segments (also none: `a/**/b`
// matches `a/b`), `?` one character, `[abc]`/`[a-z]`/`[!a]` a character class. A pattern
// without '/' matches the file name in any folder (like .gitignore).
bool glob_match(std::string_view pattern, std::string_view path);

}  // namespace armlint
