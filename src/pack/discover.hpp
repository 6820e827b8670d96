// Which files a run reads. Every file named explicitly is checked; in the directories given,
// every *.json below an `armatures` folder is checked as an armature and every *.json below a
// `models` folder is noted (read later, only if an armature needs it); .jar and .zip files given
// or met are read in place the same way. Left out of walks is what is not source: what git
// ignores (.gitignore, .git/info/exclude, the global excludes file), hidden folders, and the
// build-output folders of the Forge toolchains (Gradle's build/ and .gradle/, the IDEs' out/,
// bin/ and .idea/, the dev game's run/), where Gradle and the IDEs put copies of the resources.
#pragma once

#include <string>
#include <vector>

#include "armlint/facts.hpp"
#include "core/source_manager.hpp"

namespace armlint {

struct Input {
    FileId id = 0;
    FileKind kind = FileKind::armature;  // what its folder says
    std::string display;                 // the path as printed in messages (printable)
    std::string path;  // the real path (input_path.hpp): the file, or the archive's path
    Placement placement = Placement::kind_folder;
    bool named = false;  // named on the command line (or standard input), not met in a walk
};

struct Unreadable {
    std::string display;
    std::string reason;
    bool folder = false;  // a folder of a walk that cannot be listed
};

struct Discovery {
    std::vector<Input> inputs;  // the files to check, sorted by display path, without duplicates
    std::vector<Input> models;  // model files met in walks and archives, not read yet
    // The other members of an archive whose member was named (`x.jar!/m`): its pack, not read
    // unless a named file needs them.
    std::vector<Input> context;
    std::vector<Unreadable> unreadable;
    std::vector<std::string> warnings;  // e.g. why .gitignore files could not be read
    std::size_t skipped_folders = 0;    // folders left out as ignored or build output
    std::size_t archives = 0;           // .jar and .zip files read in place
    std::size_t skipped = 0;            // named files that are no animation file (by path)
};

struct DiscoveryOptions {
    std::string base_dir;              // absolute; the configuration's folder (globs are relative)
    std::vector<std::string> include;  // also check these *.json files
    std::vector<std::string> exclude;  // never check these
    bool use_ignores = true;           // git's ignore files and the default skips (--no-ignore)
    bool force_exclude = false;        // explicit files are excluded and ignored too
    std::uint64_t max_file_size = 64ull << 20;  // archive members and standard input
};

// Finds the files and registers each in `sources`. `-` in `paths` is standard input, whose
// bytes the caller read (`stdin_bytes`; nullptr: `-` is not given).
Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name,
                   const DiscoveryOptions& options, SourceManager& sources,
                   const std::string* stdin_bytes = nullptr);

// `path` relative to `base_dir` ('/'-separated), for matching configuration globs.
std::string relative_to(const std::string& path, const std::string& base_dir);

}  // namespace armlint
