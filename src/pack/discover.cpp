#include "pack/discover.hpp"

#include <fmt/format.h>

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <system_error>

#include "armlint/glob.hpp"
#include "armlint/utf8.hpp"
#include "kinds/registry.hpp"
#include "pack/archive.hpp"
#include "pack/git_ignore.hpp"
#include "pack/input_path.hpp"
#include "pack/resource_location.hpp"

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
    if (const std::optional<pack::AssetFolder> at = pack::asset_folder_of(folders)) {
        if (const kinds::Kind* k = kinds::kind_of_folder(at->folder)) return kind = k->id, true;
    }
    if (folders.find("/armatures/") != std::string_view::npos) {
        return kind = FileKind::armature, true;
    }
    if (folders.find("/asms/") != std::string_view::npos) {
        return kind = FileKind::state_machine, true;
    }
    return false;
}

// Where a named file sits (its real folders, '/'-separated, starting and ending with '/').
Placement placement_of(std::string_view folders, FileKind& kind) {
    if (kind_by_folder(folders, kind)) return Placement::kind_folder;
    kind = FileKind::armature;
    if (pack::asset_folder_of(folders)) return Placement::other_folder;
    return Placement::loose;
}

std::string folders_of(const std::string& real) {
    return real.substr(0, real.rfind('/') + 1);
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

    // A walked file: models are only noted, the rest are inputs.
    void walked(const std::string& real, std::string display, FileKind kind) {
        const FileId id = sources_.add_file(real, display);
        Input input{id, kind, std::move(display), real, Placement::kind_folder, false};
        (kind == FileKind::block_model ? out_.models : out_.inputs).push_back(std::move(input));
    }

    // A file named on the command line: checked as what it is (its folder, then its content).
    void named(const std::string& real, std::string display) {
        if (!real.ends_with(".json")) {
            ++out_.skipped;  // a texture, a .lang file, ...: no animation file
            return;
        }
        FileKind kind = FileKind::armature;
        const std::string folders = folders_of(real);
        const Placement placement = placement_of(folders, kind);
        if (placement == Placement::other_folder && is_blockstate_folder(folders)) {
            ++out_.skipped;
            return;
        }
        FileId id = 0;
        if (is_stream_path(real)) {
            // A pipe or /dev/stdin: it can be read once only, so it is read now.
            std::string error;
            std::unique_ptr<Source> bytes = open_input_path(real, options_.max_file_size, error);
            if (!bytes) return out_.unreadable.push_back({display, error, false});
            id = sources_.add_bytes(display, static_cast<MemorySource&>(*bytes).bytes(), real);
        } else {
            id = sources_.add_file(real, display);
        }
        out_.inputs.push_back({id, kind, std::move(display), real, placement, true});
    }

    // Standard input, checked as the file --stdin-filename names (in that file's pack).
    void standard_input(const std::string& name, const std::string& bytes) {
        const std::string display = printable(name);
        if (bytes.size() > options_.max_file_size) {
            out_.unreadable.push_back(
                {display,
                 fmt::format("more than --max-file-size {} bytes (read no further)",
                             options_.max_file_size),
                 false});
            return;
        }
        const bool has_name = name != "-" && name != "<stdin>" && !name.empty();
        const std::string real = has_name ? real_path(name) : name;
        FileKind kind = FileKind::armature;
        const Placement placement =
            has_name ? placement_of(folders_of(real), kind) : Placement::loose;
        const FileId id = sources_.add_bytes(display, bytes, real);
        out_.inputs.push_back({id, kind, display, real, placement, true});
    }

    // A .jar or .zip: its members below assets/ are read in place, as a walk reads folders.
    // With `named_member`, only that member is an input; the others are its pack.
    void archive(const std::string& real, const std::string& display,
                 const std::string* named_member = nullptr) {
        std::string error;
        std::unique_ptr<Archive> archive = Archive::open(real, {options_.max_file_size}, error);
        if (!archive) {
            out_.unreadable.push_back({display, error, false});
            return;
        }
        ++out_.archives;
        bool found = named_member == nullptr;
        for (const ArchiveMember& m : archive->members()) {
            const bool is_named = named_member != nullptr && m.name == *named_member;
            found |= is_named;
            if (!m.name.ends_with(".json")) continue;
            const std::string folders = "/" + m.name.substr(0, m.name.rfind('/') + 1);
            FileKind kind = FileKind::armature;
            const bool by_folder = kind_by_folder(folders, kind);
            if (!by_folder && !is_named) continue;
            const std::string shown = member_display_name(display, printable(m.name));
            if (!m.refused.empty()) {
                if (named_member == nullptr || is_named) {
                    out_.unreadable.push_back({shown, m.refused, false});
                }
                continue;
            }
            const FileId id = sources_.add_member(real, m.name, shown);
            Input input{id, kind, shown, real, Placement::kind_folder, is_named};
            if (!by_folder) input.placement = placement_of(folders, input.kind);
            if (named_member != nullptr && !is_named) {
                out_.context.push_back(std::move(input));
            } else {
                (kind == FileKind::block_model && !is_named ? out_.models : out_.inputs)
                    .push_back(std::move(input));
            }
        }
        if (!found) {
            out_.unreadable.push_back(
                {member_display_name(display, printable(*named_member)),
                 "No such file or directory (the archive has no member of that name)", false});
        }
    }

  private:
    static bool is_blockstate_folder(std::string_view folders) {
        const std::optional<pack::AssetFolder> at = pack::asset_folder_of(folders);
        return at && at->folder == "blockstates";
    }

    const DiscoveryOptions& options_;
    SourceManager& sources_;
    Discovery& out_;
};

// Why a path cannot be read, in the words the user knows.
std::string status_problem(const fs::path& path, std::error_code ec) {
    if (ec == std::errc::too_many_symbolic_link_levels) return "symbolic link loop";
    std::error_code link_ec;
    if (fs::is_symlink(fs::symlink_status(path, link_ec))) {
        std::error_code target_ec;
        (void)fs::status(path, target_ec);
        if (target_ec == std::errc::too_many_symbolic_link_levels) return "symbolic link loop";
        return "dangling symbolic link";
    }
    return ec ? ec.message() : "No such file or directory";
}

// One directory given on the command line, walked for *.json files and archives. The per-file
// work is string work only (a pack has thousands of files), plus libgit2's answer inside a
// repository. A folder that cannot be listed is reported, never skipped in silence.
class DirectoryWalk {
  public:
    DirectoryWalk(const fs::path& root, const DiscoveryOptions& options, IgnoreRules& ignores,
                  Collector& collect, Discovery& out)
        : root_(without_trailing_slash(root)), options_(options), collect_(collect), out_(out) {
        real_root_ = real_path(root.string());
        root_in_assets_ = has_folder(fs::path(real_root_), "assets");
        if (options.use_ignores) git_ = ignores.for_directory(real_root_);
        root_text_ = display_name(root_);
    }

    // Listed with readdir: the listing's own file type is all a plain entry needs, and a path
    // is built by appending a name (std::filesystem's iterator splits every path it makes into
    // components, which was most of the walk's time).
    void run() {
        std::vector<std::string> folders{root_.native()};
        while (!folders.empty()) {
            const std::string folder = std::move(folders.back());
            folders.pop_back();
            const std::string prefix = folder.ends_with('/') ? folder : folder + '/';
            int error = 0;
            if (DIR* dir = ::opendir(folder.c_str())) {
                for (;;) {
                    errno = 0;
                    const dirent* entry = ::readdir(dir);
                    if (entry == nullptr) {
                        error = errno;
                        break;
                    }
                    const std::string_view name = entry->d_name;
                    if (name == "." || name == "..") continue;
                    visit(prefix + std::string(name), name, entry->d_type, folders);
                }
                ::closedir(dir);
            } else {
                error = errno;
            }
            if (error != 0) {
                const std::string rest = below(folder);
                const std::string shown = rest.empty() ? root_text_ : display_of(rest) + "/";
                out_.unreadable.push_back(
                    {shown, std::error_code(error, std::generic_category()).message(),
                     !rest.empty()});
            }
        }
    }

  private:
    static fs::path without_trailing_slash(const fs::path& path) {
        std::string text = path.native();
        while (text.size() > 1 && text.ends_with('/'))
            text.pop_back();
        return text;
    }

    // The part of `path` below the root, starting with '/' (empty for the root).
    std::string below(const std::string& native) const {
        return native.substr(std::min(native.size(), root_.native().size()));
    }
    std::string real_of(const std::string& rest) const { return real_root_ + rest; }
    std::string display_of(const std::string& rest) const {
        return root_text_ == "." ? printable(rest.substr(1)) : root_text_ + printable(rest);
    }

    // One entry of a listing: a folder to walk, or a file to look at. A file system that does
    // not say the type in its listing is asked (lstat).
    void visit(std::string path, std::string_view name, unsigned char type,
               std::vector<std::string>& folders) {
        if (type == DT_UNKNOWN) {
            struct stat st {};
            if (::lstat(path.c_str(), &st) == 0) {
                type = S_ISLNK(st.st_mode)   ? DT_LNK
                       : S_ISDIR(st.st_mode) ? DT_DIR
                       : S_ISREG(st.st_mode) ? DT_REG
                                             : DT_UNKNOWN;
            }
        }
        if (type == DT_DIR) {
            if (skip_folder(path, name)) {
                ++out_.skipped_folders;
            } else {
                folders.push_back(std::move(path));
            }
        } else {
            visit_file(path, type == DT_LNK, type == DT_REG);
        }
    }

    bool skip_folder(const std::string& path, std::string_view folder_name) {
        const std::string name(folder_name);
        const std::string rest = below(path);
        if (options_.use_ignores) {
            if (is_hidden(name)) return true;
            const bool in_assets = root_in_assets_ || rest.find("/assets/") != std::string::npos;
            if (is_build_output(name) && !in_assets) return true;
            if (git_ && git_->ignores(real_of(rest))) return true;
        }
        return !options_.exclude.empty() &&
               matches_any(options_.exclude, relative_to(real_of(rest), options_.base_dir) + "/");
    }

    void visit_file(const std::string& native, bool link, bool regular) {
        const bool archive = is_archive_path(native);
        if (!archive && !native.ends_with(".json")) return;
        const std::string rest = below(native);
        const std::string real = real_of(rest);
        // The root's own folders count: `armlint check assets/mod/armatures` reads armatures.
        FileKind kind = FileKind::armature;
        const bool by_folder = !archive && kind_by_folder(folders_of(real), kind);
        const bool any_globs = !options_.include.empty() || !options_.exclude.empty();
        std::string relative;
        if (any_globs) relative = relative_to(real, options_.base_dir);
        const bool included = any_globs && matches_any(options_.include, relative);
        if (!archive && !by_folder && !included) return;
        if (any_globs && matches_any(options_.exclude, relative)) return;
        if (git_ && git_->ignores(real)) return;
        const std::string display = display_of(rest);
        std::error_code ec;
        // The listing's own file type for a plain entry (no stat); a link's target is stat'ed.
        const fs::file_status status =
            link ? fs::status(native, ec)
                 : fs::file_status(regular ? fs::file_type::regular : fs::file_type::unknown);
        if (link && (ec || !fs::exists(status))) {
            out_.unreadable.push_back({display, status_problem(native, ec), false});
        } else if (fs::is_regular_file(status)) {
            if (archive) {
                collect_.archive(link ? real_path(real) : real, display);
            } else {
                collect_.walked(link ? real_path(real) : real, display, kind);
            }
        }
    }

    fs::path root_;
    std::string real_root_;
    const DiscoveryOptions& options_;
    Collector& collect_;
    Discovery& out_;
    const GitIgnore* git_ = nullptr;
    bool root_in_assets_ = false;
    std::string root_text_;
};

// --force-exclude: whether a file named on the command line is left out like a walked one.
bool force_excluded(const std::string& real, const DiscoveryOptions& options,
                    IgnoreRules& ignores) {
    if (matches_any(options.exclude, relative_to(real, options.base_dir))) return true;
    if (!options.use_ignores) return false;
    const fs::path absolute(real);
    bool in_assets = false;
    for (const fs::path& part : absolute.parent_path().relative_path()) {
        const std::string name = part.string();
        if (name == "assets") in_assets = true;
        if (is_hidden(name) || (is_build_output(name) && !in_assets)) return true;
    }
    const GitIgnore* git = ignores.for_directory(absolute.parent_path());
    return git && git->ignores(absolute);
}

void sort_unique(std::vector<Input>& inputs) {
    std::stable_sort(inputs.begin(), inputs.end(),
                     [](const Input& a, const Input& b) { return a.display < b.display; });
    inputs.erase(std::unique(inputs.begin(), inputs.end(),
                             [](const Input& a, const Input& b) { return a.display == b.display; }),
                 inputs.end());
}

// One path of the command line.
void discover_path(const std::string& path, const DiscoveryOptions& options, IgnoreRules& ignores,
                   Collector& collect, Discovery& out) {
    if (std::optional<MemberPath> member = split_member_path(path)) {
        collect.archive(real_path(member->archive), display_name(member->archive), &member->member);
        return;
    }
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
        out.unreadable.push_back({printable(path), status_problem(path, ec), false});
        return;
    }
    if (fs::is_directory(status)) {
        DirectoryWalk(path, options, ignores, collect, out).run();
        return;
    }
    const std::string real = real_path(path);
    if (options.force_exclude && force_excluded(real, options, ignores)) return;
    if (is_archive_path(path)) {
        collect.archive(real, display_name(path));
    } else {
        collect.named(real, display_name(path));
    }
}

}  // namespace

std::string relative_to(const std::string& path, const std::string& base_dir) {
    const fs::path base = real_path(base_dir.empty() ? "." : base_dir);
    const fs::path absolute = fs::path(path).is_absolute() ? fs::path(path).lexically_normal()
                                                           : fs::path(real_path(path));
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
            if (stdin_bytes != nullptr) collect.standard_input(stdin_name, *stdin_bytes);
        } else {
            discover_path(path, options, ignores, collect, out);
        }
    }
    sort_unique(out.inputs);
    sort_unique(out.models);
    std::sort(out.unreadable.begin(), out.unreadable.end(),
              [](const Unreadable& a, const Unreadable& b) { return a.display < b.display; });
    return out;
}

}  // namespace armlint
