// What git ignores: every .gitignore, .git/info/exclude and the user's global excludes file
// (core.excludesFile), answered by libgit2 exactly as git answers, for the repository that holds
// a directory walk. Outside a repository git reads no ignore file, and neither does armlint.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace armlint {

class GitIgnore {
  public:
    // The rules of the repository holding `directory` (an absolute path); nullptr when it is in
    // no repository, or when the rules cannot be read (`problem` then says why: libgit2 is not
    // installed, the repository is broken, ...).
    static std::unique_ptr<GitIgnore> for_directory(const std::filesystem::path& directory,
                                                    std::string& problem);
    ~GitIgnore();
    GitIgnore(const GitIgnore&) = delete;
    GitIgnore& operator=(const GitIgnore&) = delete;

    // Whether git ignores this absolute path (a file or a folder) of the repository.
    bool ignores(const std::filesystem::path& path) const;
    const std::filesystem::path& work_tree() const { return work_tree_; }

    struct Api;  // the libgit2 functions, loaded once (git_ignore.cpp)

  private:
    GitIgnore(const Api& api, void* repository, std::filesystem::path work_tree)
        : api_(api), repository_(repository), work_tree_(std::move(work_tree)) {}
    const Api& api_;
    void* repository_;
    std::filesystem::path work_tree_;
};

}  // namespace armlint
