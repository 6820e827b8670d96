// Which files `armlint check PATH...` reads: every file named explicitly, and every *.json below a
// folder named `armatures` inside the directories given, minus what is not source: what git
// ignores (.gitignore, .git/info/exclude, the global excludes file), hidden folders, and the
// build-output folders of the Forge toolchains (Gradle's build/ and .gradle/, the IDEs' out/,
// bin/ and .idea/, the dev game's run/), where Gradle and the IDEs put copies of the resources.
#pragma once

#include <string>
#include <vector>

namespace armlint {

struct Input {
    std::string path;     // what to open
    std::string display;  // the path as printed in messages (printable)
    bool is_stdin = false;
};

struct Unreadable {
    std::string display;
    std::string reason;
};

struct Discovery {
    std::vector<Input> inputs;  // sorted by display path, without duplicates
    std::vector<Unreadable> unreadable;
    std::vector<std::string> warnings;  // e.g. why .gitignore files could not be read
    std::size_t skipped_folders = 0;    // folders left out as ignored or build output
};

struct DiscoveryOptions {
    std::string base_dir;              // absolute; the configuration's folder (globs are relative)
    std::vector<std::string> include;  // also check these *.json files
    std::vector<std::string> exclude;  // never check these
    bool use_ignores = true;           // git's ignore files and the default skips (--no-ignore)
    bool force_exclude = false;        // explicit files are excluded and ignored too
};

Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name,
                   const DiscoveryOptions& options = {});

// `path` relative to `base_dir` ('/'-separated), for matching configuration globs.
std::string relative_to(const std::string& path, const std::string& base_dir);

}  // namespace armlint
