#include "json/pointer.hpp"

#include "armlint/utf8.hpp"

namespace armlint::json {

void append_pointer_token(std::string& out, std::string_view token) {
    out.push_back('/');
    for (char c : valid_utf8(token)) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out.push_back(c);
        }
    }
}

}  // namespace armlint::json
