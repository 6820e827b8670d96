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

void walk_directory(const fs::path& root, const WalkFilter& filter, Discovery& out) {
    std::error_code ec;
    auto options = fs::directory_options::skip_permission_denied;
    for (fs::recursive_directory_iterator it(root, options, ec), end; !ec && it != end;
         it.increment(ec)) {
        std::error_code type_ec;
        if (!it->is_regular_file(type_ec) || it->path().extension() != ".json") continue;
        const std::string relative = relative_to(it->path().string(), filter.base_dir);
        if (matches_any(filter.exclude, relative)) continue;
        if (below_armatures_folder(it->path()) || matches_any(filter.include, relative)) {
            out.inputs.push_back({display_name(it->path())});
        }
    }
    if (ec) out.unreadable.push_back({display_name(root), ec.message()});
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
