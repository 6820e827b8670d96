#include "pack/git_ignore.hpp"

#include <git2.h>

#include <system_error>

#include "pack/shared_library.hpp"

namespace armlint {

namespace fs = std::filesystem;

// The libgit2 functions armlint calls, typed from libgit2's own header.
struct GitIgnore::Api {
    std::unique_ptr<SharedLibrary> library;
    decltype(git_libgit2_init)* init = nullptr;
    decltype(git_libgit2_opts)* opts = nullptr;
    decltype(git_repository_open_ext)* open = nullptr;
    decltype(git_repository_workdir)* workdir = nullptr;
    decltype(git_repository_free)* free = nullptr;
    decltype(git_ignore_path_is_ignored)* is_ignored = nullptr;
    decltype(git_error_last)* last_error = nullptr;

    bool complete() const {
        return init && opts && open && workdir && free && is_ignored && last_error;
    }
};

namespace {

// Loads libgit2 once per process. nullptr when it is missing or incomplete.
const GitIgnore::Api* load_api(std::string& problem);

// A folder holds a repository's .git (a folder, or a file in worktrees and submodules).
bool in_repository(fs::path directory) {
    std::error_code ec;
    for (;;) {
        if (fs::exists(directory / ".git", ec)) return true;
        if (!directory.has_relative_path()) return false;
        directory = directory.parent_path();
    }
}

}  // namespace

std::unique_ptr<GitIgnore> GitIgnore::for_directory(const fs::path& directory,
                                                    std::string& problem) {
    // Looking for .git first keeps libgit2 unloaded for walks outside any repository.
    if (!in_repository(directory)) return nullptr;
    const Api* api = load_api(problem);
    if (api == nullptr) return nullptr;
    git_repository* repository = nullptr;
    if (api->open(&repository, directory.c_str(), 0, nullptr) != 0) {
        const git_error* e = api->last_error();
        problem = e && e->message ? e->message : "not a readable git repository";
        return nullptr;
    }
    const char* workdir = api->workdir(repository);
    if (workdir == nullptr) {  // a bare repository has no files to ignore
        api->free(repository);
        return nullptr;
    }
    return std::unique_ptr<GitIgnore>(new GitIgnore(*api, repository, fs::path(workdir)));
}

GitIgnore::~GitIgnore() {
    api_.free(static_cast<git_repository*>(repository_));
}

bool GitIgnore::ignores(const fs::path& path) const {
    const fs::path relative = path.lexically_relative(work_tree_);
    if (relative.empty() || *relative.begin() == "..") return false;
    int ignored = 0;
    if (api_.is_ignored(&ignored, static_cast<git_repository*>(repository_),
                        relative.generic_string().c_str()) != 0) {
        return false;
    }
    return ignored != 0;
}

namespace {

const GitIgnore::Api* load_api(std::string& problem) {
    static std::string load_problem;
    static const GitIgnore::Api* api = []() -> const GitIgnore::Api* {
        static GitIgnore::Api loaded;
        loaded.library = SharedLibrary::open(ARMLINT_LIBGIT2_SONAME, load_problem);
        if (!loaded.library) return nullptr;
        const SharedLibrary& lib = *loaded.library;
        loaded.init = lib.function<decltype(git_libgit2_init)>("git_libgit2_init");
        loaded.opts = lib.function<decltype(git_libgit2_opts)>("git_libgit2_opts");
        loaded.open = lib.function<decltype(git_repository_open_ext)>("git_repository_open_ext");
        loaded.workdir = lib.function<decltype(git_repository_workdir)>("git_repository_workdir");
        loaded.free = lib.function<decltype(git_repository_free)>("git_repository_free");
        loaded.is_ignored =
            lib.function<decltype(git_ignore_path_is_ignored)>("git_ignore_path_is_ignored");
        loaded.last_error = lib.function<decltype(git_error_last)>("git_error_last");
        if (!loaded.complete()) {
            load_problem = std::string(ARMLINT_LIBGIT2_SONAME) + " lacks a function armlint needs";
            return nullptr;
        }
        loaded.init();
        // armlint only reads ignore rules: a checkout owned by another user (a CI container,
        // a mounted folder) is as safe to read as any other folder.
        loaded.opts(GIT_OPT_SET_OWNER_VALIDATION, 0);
        return &loaded;
    }();
    if (api == nullptr) problem = load_problem;
    return api;
}

}  // namespace

}  // namespace armlint
