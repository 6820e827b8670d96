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

// Extra globs for the directory walk (from the configuration), relative to `base_dir`.
struct WalkFilter {
    std::string base_dir;              // absolute; empty: the current directory
    std::vector<std::string> include;  // also check these *.json files
    std::vector<std::string> exclude;  // never check these
};

Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name,
                   const WalkFilter& filter = {});

// `path` relative to `base_dir` ('/'-separated), for matching configuration globs.
std::string relative_to(const std::string& path, const std::string& base_dir);

}  // namespace armlint::cli
