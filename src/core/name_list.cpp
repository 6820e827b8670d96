#include "core/name_list.hpp"

#include "armlint/utf8.hpp"

namespace armlint {

std::string name_list(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& name : names)
        out += (out.empty() ? "" : ", ") + printable(name);
    return out.empty() ? "(none)" : out;
}

}  // namespace armlint
