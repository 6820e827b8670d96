#include "cli/discover.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "armlint/glob.hpp"

namespace armlint::cli {

namespace fs = std::filesystem;

namespace {

// The current directory, asked for once: a pack has thousands of files.
const fs::path& working_directory() {
    static const fs::path cwd = [] {
        std::error_code ec;
        fs::path p = fs::current_path(ec);
        return ec ? fs::path("/") : p;
    }();
    return cwd;
}

fs::path absolute_path(const fs::path& path) {
    return (path.is_absolute() ? path : working_directory() / path).lexically_normal();
}

// True when a folder named `armatures` contains the file (the layout Forge reads:
// assets/<modid>/armatures/**.json).
bool below_armatures_folder(const fs::path& file) {
    const fs::path folder = absolute_path(file).parent_path();
    return std::any_of(folder.begin(), folder.end(),
                       [](const fs::path& part) { return part == "armatures"; });
}

std::string display_name(const fs::path& path) {
    std::string s = path.lexically_normal().generic_string();
    return s.starts_with("./") ? s.substr(2) : s;
}

bool matches_any(const std::vector<std::string>& globs, const std::string& relative) {
    return std::any_of(globs.begin(), globs.end(),
                       [&](const std::string& g) { return glob_match(g, relative); });
}

// Walks `root` for *.json files. The per-file work is string work only (a pack has thousands of
// files): whether `root` itself lies below an `armatures` folder is settled once, and below it
// only the part of each path under `root` is searched for the folder name.
void walk_directory(const fs::path& root, const WalkFilter& filter, Discovery& out) {
    std::error_code ec;
    const std::string root_text = display_name(root);
    const bool root_below = below_armatures_folder(root / "x");
    const bool any_globs = !filter.include.empty() || !filter.exclude.empty();
    auto options = fs::directory_options::skip_permission_denied;
    for (fs::recursive_directory_iterator it(root, options, ec), end; !ec && it != end;
         it.increment(ec)) {
        std::error_code type_ec;
        const std::string& native = it->path().native();
        if (!native.ends_with(".json") || !it->is_regular_file(type_ec)) continue;
        // The iterator's paths start with `root` as given; keep what follows it.
        const std::string below = native.substr(std::min(native.size(), root.native().size()));
        const std::string display =
            root_text == "." ? below.substr(below.starts_with('/') ? 1 : 0) : root_text + below;
        std::string folders = "/";
        folders += below.substr(0, below.rfind('/') + 1);
        const bool in_armatures = root_below || folders.find("/armatures/") != std::string::npos;
        if (!any_globs) {
            if (in_armatures) out.inputs.push_back({display});
            continue;
        }
        const std::string relative = relative_to(native, filter.base_dir);
        if (matches_any(filter.exclude, relative)) continue;
        if (in_armatures || matches_any(filter.include, relative)) out.inputs.push_back({display});
    }
    if (ec) out.unreadable.push_back({root_text, ec.message()});
}

}  // namespace

std::string relative_to(const std::string& path, const std::string& base_dir) {
    const fs::path base = base_dir.empty() ? working_directory() : absolute_path(base_dir);
    const fs::path absolute = absolute_path(path);
    const fs::path relative = absolute.lexically_relative(base);
    return relative.empty() ? absolute.generic_string() : relative.generic_string();
}

Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name,
                   const WalkFilter& filter) {
    Discovery out;
    for (const std::string& path : paths) {
        if (path == "-") {
            out.inputs.push_back({stdin_name, true});
            continue;
        }
        std::error_code ec;
        const fs::file_status status = fs::status(path, ec);
        if (ec || !fs::exists(status)) {
            out.unreadable.push_back({path, ec ? ec.message() : "No such file or directory"});
        } else if (fs::is_directory(status)) {
            walk_directory(path, filter, out);
        } else {
            out.inputs.push_back({display_name(path)});
        }
    }
    std::stable_sort(out.inputs.begin(), out.inputs.end(),
                     [](const Input& a, const Input& b) { return a.display < b.display; });
    out.inputs.erase(std::unique(out.inputs.begin(), out.inputs.end(),
                                 [](const Input& a, const Input& b) {
                                     return a.display == b.display && a.is_stdin == b.is_stdin;
                                 }),
                     out.inputs.end());
    return out;
}

}  // namespace armlint::cli
