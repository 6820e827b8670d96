// RFC 6901 JSON pointers, as diagnostics name the value at fault.
#pragma once

#include <string>
#include <string_view>

namespace armlint::json {

// Appends "/token" to a pointer, escaping '~' and '/'. Invalid UTF-8 becomes U+FFFD, as Gson
// decodes it: the pointer names the key Forge sees.
void append_pointer_token(std::string& pointer, std::string_view token);

}  // namespace armlint::json
