#include "pack/discover.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <system_error>

#include "armlint/glob.hpp"
#include "armlint/utf8.hpp"
#include "pack/archive.hpp"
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

// What a walked file is, from the folders it is in ('/'-separated, starting and ending with
// '/'); false when walks do not read it. A file's content can still say it is something else
// (an animation state machine kept under armatures/).
bool kind_by_folder(std::string_view folders, FileKind& kind) {
    // Inside a pack, the folder after assets/<ns>/ says it; elsewhere, any armatures/ folder.
    const std::size_t assets = folders.rfind("/assets/");
    if (assets != std::string_view::npos) {
        const std::string_view rest = folders.substr(assets + 8);
        const std::size_t slash = rest.find('/');
        const std::string_view folder =
            slash == std::string_view::npos
                ? std::string_view()
                : rest.substr(slash + 1, rest.find('/', slash + 1) - slash - 1);
        if (folder == "armatures") return kind = FileKind::armature, true;
        if (folder == "models") return kind = FileKind::block_model, true;
        if (folder == "asms") return kind = FileKind::state_machine, true;
    }
    if (folders.find("/armatures/") != std::string_view::npos) {
        return kind = FileKind::armature, true;
    }
    if (folders.find("/asms/") != std::string_view::npos) {
        return kind = FileKind::state_machine, true;
    }
    return false;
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

// Registers files as discovery finds them.
class Collector {
  public:
    Collector(const DiscoveryOptions& options, SourceManager& sources, Discovery& out)
        : options_(options), sources_(sources), out_(out) {}

    // A walked file: models are only noted; `checked` files (named explicitly) are inputs.
    void file(const fs::path& path, std::string display, FileKind kind, bool named = false) {
        const FileId id = sources_.add_file(path.string(), display);
        Input input{id, kind, std::move(display), path.string()};
        const bool noted = kind == FileKind::block_model && !named;
        (noted ? out_.models : out_.inputs).push_back(std::move(input));
    }

    // A .jar or .zip: its members below assets/ are read in place, as a walk reads folders.
    void archive(const fs::path& path, const std::string& display) {
        std::string error;
        std::unique_ptr<Archive> archive =
            Archive::open(path.string(), {options_.max_file_size, 100}, error);
        if (!archive) {
            out_.unreadable.push_back({display, error});
            return;
        }
        ++out_.archives;
        for (const ArchiveMember& m : archive->members()) {
            if (!m.name.ends_with(".json")) continue;
            const std::string folders = "/" + m.name.substr(0, m.name.rfind('/') + 1);
            FileKind kind = FileKind::armature;
            if (!kind_by_folder(folders, kind)) continue;
            const std::string shown = member_display_name(display, printable(m.name));
            if (!m.refused.empty()) {
                out_.unreadable.push_back({shown, m.refused});
                continue;
            }
            const FileId id = sources_.add_member(path.string(), m.name, shown);
            Input input{id, kind, shown, path.string()};
            (kind == FileKind::block_model ? out_.models : out_.inputs).push_back(input);
        }
    }

  private:
    const DiscoveryOptions& options_;
    SourceManager& sources_;
    Discovery& out_;
};

// One directory given on the command line, walked for *.json files and archives. The per-file
// work is string work only (a pack has thousands of files), plus libgit2's answer inside a
// repository.
class DirectoryWalk {
  public:
    DirectoryWalk(const fs::path& root, const DiscoveryOptions& options, IgnoreRules& ignores,
                  Collector& collect, Discovery& out)
        : root_(root), options_(options), collect_(collect), out_(out) {
        const fs::path absolute = absolute_path(root);
        root_folders_ = "/" + absolute.generic_string() + "/";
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
            } else {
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
        const fs::path& path = entry.path();
        const std::string& native = path.native();
        const bool archive = is_archive_path(native);
        if (!archive && !native.ends_with(".json")) return;
        const std::string rest = below(path);
        // The root's own folders count: `armlint check assets/mod/armatures` reads armatures.
        const std::string folders = root_folders_ + rest.substr(1, rest.rfind('/'));
        FileKind kind = FileKind::armature;
        const bool by_folder = !archive && kind_by_folder(folders, kind);
        const bool any_globs = !options_.include.empty() || !options_.exclude.empty();
        std::string relative;
        if (any_globs) relative = relative_to(path.string(), options_.base_dir);
        const bool included = any_globs && matches_any(options_.include, relative);
        if (!archive && !by_folder && !included) return;
        if (any_globs && matches_any(options_.exclude, relative)) return;
        if (git_ && git_->ignores(absolute_path(path))) return;
        const std::string display =
            root_text_ == "." ? printable(rest.substr(1)) : root_text_ + printable(rest);
        std::error_code ec;
        if (entry.is_regular_file(ec)) {
            if (archive) {
                collect_.archive(path, display);
            } else {
                collect_.file(path, display, kind);
            }
        } else if (entry.is_symlink(ec) && !fs::exists(entry.status(ec))) {
            out_.unreadable.push_back({display, "dangling symbolic link"});
        }
    }

    fs::path root_;
    const DiscoveryOptions& options_;
    Collector& collect_;
    Discovery& out_;
    const GitIgnore* git_ = nullptr;
    std::string root_folders_;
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

// A file named on the command line: a model under models/ is read only for the armatures that
// need it; anything else is checked (as an armature, unless its content says otherwise).
FileKind explicit_kind(const fs::path& path) {
    const std::string folders = "/" + absolute_path(path).parent_path().generic_string() + "/";
    FileKind kind = FileKind::armature;
    kind_by_folder(folders, kind);
    return kind;
}

void sort_unique(std::vector<Input>& inputs) {
    std::stable_sort(inputs.begin(), inputs.end(),
                     [](const Input& a, const Input& b) { return a.display < b.display; });
    inputs.erase(std::unique(inputs.begin(), inputs.end(),
                             [](const Input& a, const Input& b) { return a.display == b.display; }),
                 inputs.end());
}

}  // namespace

std::string relative_to(const std::string& path, const std::string& base_dir) {
    const fs::path base = base_dir.empty() ? working_directory() : absolute_path(base_dir);
    const fs::path absolute = absolute_path(path);
    const fs::path relative = absolute.lexically_relative(base);
    return relative.empty() ? absolute.generic_string() : relative.generic_string();
}

Discovery discover(const std::vector<std::string>& paths, const std::string& stdin_name,
                   const DiscoveryOptions& options, SourceManager& sources,
                   const std::string* stdin_bytes) {
    Discovery out;
    IgnoreRules ignores(out);
    Collector collect(options, sources, out);
    for (const std::string& path : paths) {
        if (path == "-") {
            const std::string display = printable(stdin_name);
            if (stdin_bytes == nullptr) continue;
            if (stdin_bytes->size() > options.max_file_size) {
                out.unreadable.push_back(
                    {display, fmt::format("more than --max-file-size {} bytes (read no further)",
                                          options.max_file_size)});
                continue;
            }
            const FileId id = sources.add_bytes(display, *stdin_bytes);
            out.inputs.push_back({id, FileKind::armature, display, stdin_name});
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
            DirectoryWalk(path, options, ignores, collect, out).run();
        } else if (options.force_exclude && force_excluded(path, options, ignores)) {
            continue;
        } else if (is_archive_path(path)) {
            collect.archive(path, display_name(path));
        } else {
            collect.file(path, display_name(path), explicit_kind(path), true);
        }
    }
    sort_unique(out.inputs);
    sort_unique(out.models);
    std::sort(out.unreadable.begin(), out.unreadable.end(),
              [](const Unreadable& a, const Unreadable& b) { return a.display < b.display; });
    return out;
}

}  // namespace armlint
