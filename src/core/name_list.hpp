// Names in a message ("its clips are: a, b, c"): each made printable, "(none)" for none.
#pragma once

#include <string>
#include <vector>

namespace armlint {

std::string name_list(const std::vector<std::string>& names);

}  // namespace armlint
