// The unified diff `--diff` prints: what --fix would write, as `patch -p0` and `git apply -p0`
// read it (both file names are the path as checked).
#pragma once

#include <string>
#include <string_view>

namespace armlint::fix {

// Empty when the texts are equal. Line endings are kept as they are in each text.
std::string unified_diff(std::string_view before, std::string_view after, const std::string& path);

}  // namespace armlint::fix
