#include "pack/discover.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <system_error>

#include "armlint/glob.hpp"
#include "armlint/utf8.hpp"
#include "pack/git_ignore.hpp"

namespace armlint {

namespace fs = std::filesystem;

namespace {

// Where Gradle, Eclipse, IntelliJ and ForgeGradle's dev game put copies of the resources
// (.gradle/ and .idea/ are hidden folders, skipped anyway). Only folders above a pack's
// `assets/` are build output: `assets/mod/armatures/out/` is a mod's own folder.
constexpr std::string_view kBuildOutputFolders[] = {"build", "out", "bin", "run"};

bool is_build_output(std::string_view name) {
    return std::find(std::begin(kBuildOutputFolders), std::end(kBuildOutputFolders), name) !=
           std::end(kBuildOutputFolders);
}

bool is_hidden(std::string_view name) {
    return name.size() > 1 && name.front() == '.' && name != "..";
}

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

bool has_folder(const fs::path& folder, std::string_view name) {
    return std::any_of(folder.begin(), folder.end(),
                       [&](const fs::path& part) { return part == name; });
}

std::string display_name(const fs::path& path) {
    std::string s = path.lexically_normal().generic_string();
    return printable(s.starts_with("./") ? s.substr(2) : s);
}

bool matches_any(const std::vector<std::string>& globs, const std::string& relative) {
    return std::any_of(globs.begin(), globs.end(),
                       [&](const std::string& g) { return glob_match(g, relative); });
}

// Git's rules per repository, opened once per run for every root inside it.
class IgnoreRules {
  public:
    explicit IgnoreRules(Discovery& out) : out_(out) {}
    const GitIgnore* for_directory(const fs::path& absolute_dir) {
        std::string problem;
        for (const auto& [tree, rules] : repositories_) {
            const fs::path rel = absolute_dir.lexically_relative(tree);
            if (!rel.empty() && *rel.begin() != "..") return rules.get();
        }
        std::unique_ptr<GitIgnore> rules = GitIgnore::for_directory(absolute_dir, problem);
        if (!problem.empty()) {
            out_.warnings.push_back("cannot read git's ignore files (" + problem +
                                    "); build-output folders are still skipped");
        }
        if (!rules) return nullptr;
        const fs::path tree = rules->work_tree();
        return (repositories_[tree] = std::move(rules)).get();
    }

  private:
    Discovery& out_;
    std::map<fs::path, std::unique_ptr<GitIgnore>> repositories_;
};

// One directory given on the command line, walked for *.json files. The per-file work is
// string work only (a pack has thousands of files), plus libgit2's answer inside a repository.
class DirectoryWalk {
  public:
    DirectoryWalk(const fs::path& root, const DiscoveryOptions& options, IgnoreRules& ignores,
                  Discovery& out)
        : root_(root), options_(options), out_(out) {
        const fs::path absolute = absolute_path(root);
        root_in_armatures_ = has_folder(absolute, "armatures");
        root_in_assets_ = has_folder(absolute, "assets");
        if (options.use_ignores) git_ = ignores.for_directory(absolute);
        root_text_ = display_name(root);
    }

    void run() {
        std::error_code ec;
        const auto options = fs::directory_options::skip_permission_denied;
        fs::recursive_directory_iterator it(root_, options, ec), end;
        for (; !ec && it != end; it.increment(ec)) {
            std::error_code type_ec;
            const fs::directory_entry& entry = *it;
            if (entry.is_directory(type_ec)) {
                if (skip_folder(entry.path())) {
                    it.disable_recursion_pending();
                    ++out_.skipped_folders;
                }
            } else if (entry.path().native().ends_with(".json")) {
                visit_file(entry);
            }
        }
        if (ec) out_.unreadable.push_back({root_text_, ec.message()});
    }

  private:
    // The part of `path` below the root, starting with '/'.
    std::string below(const fs::path& path) const {
        const std::string& native = path.native();
        return native.substr(std::min(native.size(), root_.native().size()));
    }

    bool skip_folder(const fs::path& path) {
        const std::string name = path.filename().string();
        const std::string rest = below(path);
        if (options_.use_ignores) {
            if (is_hidden(name)) return true;
            const bool in_assets = root_in_assets_ || rest.find("/assets/") != std::string::npos;
            if (is_build_output(name) && !in_assets) return true;
            if (git_ && git_->ignores(absolute_path(path))) return true;
        }
        return !options_.exclude.empty() &&
               matches_any(options_.exclude, relative_to(path.string(), options_.base_dir) + "/");
    }

    void visit_file(const fs::directory_entry& entry) {
        std::error_code ec;
        const fs::path& path = entry.path();
        const std::string rest = below(path);
        const std::string folders = rest.substr(0, rest.rfind('/') + 1);
        const bool in_armatures =
            root_in_armatures_ || folders.find("/armatures/") != std::string::npos;
        const bool any_globs = !options_.include.empty() || !options_.exclude.empty();
        std::string relative;
        if (any_globs) relative = relative_to(path.string(), options_.base_dir);
        if (!in_armatures && !(any_globs && matches_any(options_.include, relative))) return;
        if (any_globs && matches_any(options_.exclude, relative)) return;
        if (git_ && git_->ignores(absolute_path(path))) return;
        const std::string display =
            root_text_ == "." ? printable(rest.substr(1)) : root_text_ + printable(rest);
        if (entry.is_regular_file(ec)) {
            out_.inputs.push_back({path.string(), display});
        } else if (entry.is_symlink(ec) && !fs::exists(entry.status(ec))) {
            out_.unreadable.push_back({display, "dangling symbolic link"});
        }
    }

    fs::path root_;
    const DiscoveryOptions& options_;
    Discovery& out_;
    const GitIgnore* git_ = nullptr;
    bool root_in_armatures_ = false;
    bool root_in_assets_ = false;
    std::string root_text_;
};

// --force-exclude: whether a file named on the command line is left out like a walked one.
bool force_excluded(const fs::path& path, const DiscoveryOptions& options, IgnoreRules& ignores) {
    if (matches_any(options.exclude, relative_to(path.string(), options.base_dir))) return true;
    if (!options.use_ignores) return false;
    const fs::path absolute = absolute_path(path);
    bool in_assets = false;
    for (const fs::path& part : absolute.parent_path().relative_path()) {
        const std::string name = part.string();
        if (name == "assets") in_assets = true;
        if (is_hidden(name) || (is_build_output(name) && !in_assets)) return true;
    }
    const GitIgnore* git = ignores.for_directory(absolute.parent_path());
    return git && git->ignores(absolute);
}

}  // namespace

std::string relative_to(const std::string& path, const std::string& base_dir) {
    const fs::path base = base_dir.empty() ? working_directory() : absolute_path(base_dir);
    const fs::path absolute = absolute_path(path);
    const fs::path relative = absolute.lexically_relative(base);
    return relative.empty() ? absolute.generic_string() : relative.generic_string();
}

Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name,
                   const DiscoveryOptions& options) {
    Discovery out;
    IgnoreRules ignores(out);
    for (const std::string& path : paths) {
        if (path == "-") {
            out.inputs.push_back({"", printable(stdin_name), true});
            continue;
        }
        std::error_code ec;
        const fs::file_status status = fs::status(path, ec);
        if (ec || !fs::exists(status)) {
            std::error_code link_ec;
            const bool dangling = fs::is_symlink(fs::symlink_status(path, link_ec));
            out.unreadable.push_back({printable(path), dangling ? "dangling symbolic link"
                                                       : ec     ? ec.message()
                                                                : "No such file or directory"});
        } else if (fs::is_directory(status)) {
            DirectoryWalk(path, options, ignores, out).run();
        } else if (!options.force_exclude || !force_excluded(path, options, ignores)) {
            out.inputs.push_back({path, display_name(path)});
        }
    }
    std::stable_sort(out.inputs.begin(), out.inputs.end(),
                     [](const Input& a, const Input& b) { return a.display < b.display; });
    out.inputs.erase(std::unique(out.inputs.begin(), out.inputs.end(),
                                 [](const Input& a, const Input& b) {
                                     return a.display == b.display && a.is_stdin == b.is_stdin;
                                 }),
                     out.inputs.end());
    std::sort(out.unreadable.begin(), out.unreadable.end(),
              [](const Unreadable& a, const Unreadable& b) { return a.display < b.display; });
    return out;
}

}  // namespace armlint
