// Path globs for configuration (`per-file-ignores`, `include`, `exclude`), matched against
// '/'-separated relative paths.
#pragma once

#include <cstddef>
#include <string_view>

namespace armlint {

// `*` matches within one path segment, `**` any number of segments (also none: `a/**/b`
// matches `a/b`), `?` one character, `[abc]`/`[a-z]`/`[!a]` a character class. As in
// .gitignore: a pattern without '/' (but a trailing one) matches a file or folder name at any
// depth (`build` matches `x/build/y.json`); one with a '/' is anchored at the start; a pattern
// that matches a folder matches everything below it; a trailing '/' matches folders only.
// `tries`, when given, gets the number of (pattern, path) positions the matcher tried: the work
// done, which each position tried once bounds by about pattern x path x depth (a test asserts it).
bool glob_match(std::string_view pattern, std::string_view path, std::size_t* tries = nullptr);

}  // namespace armlint
