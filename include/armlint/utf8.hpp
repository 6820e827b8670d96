// UTF-8 validation, the way Java's decoder (and so Gson) treats invalid bytes.
#pragma once

#include <string>
#include <string_view>

namespace armlint {

bool is_valid_utf8(std::string_view text);

// Replaces each maximal invalid subsequence with U+FFFD, as Java's UTF-8 decoder does, so
// every output is valid UTF-8 and names match what Forge sees.
std::string valid_utf8(std::string_view text);

}  // namespace armlint
