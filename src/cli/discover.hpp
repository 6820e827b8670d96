// Which files `armlint check PATH...` reads: explicit files always, and every *.json below a
// folder named `armatures` inside the directories given.
#pragma once

#include <string>
#include <vector>

namespace armlint::cli {

struct Input {
    std::string display;  // the path as printed in messages
    bool is_stdin = false;
};

struct Unreadable {
    std::string display;
    std::string reason;
};

struct Discovery {
    std::vector<Input> inputs;  // sorted by display path, without duplicates
    std::vector<Unreadable> unreadable;
};

Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name);

}  // namespace armlint::cli
