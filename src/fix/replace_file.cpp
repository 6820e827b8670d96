#include "fix/replace_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/write_all.hpp"

namespace armlint::fix {

namespace fs = std::filesystem;

namespace {

int renamed(const std::string& from, const std::string& to, const ReplaceOptions& options) {
    if (options.fail_rename) {
        errno = EIO;
        return -1;
    }
    return ::rename(from.c_str(), to.c_str());
}

// Writes `text` to a temporary file next to `target`, with `mode` (and `owner`'s owner when
// given), flushes it and renames it over `target`.
bool write_through_temporary(const fs::path& target, const std::string& text, mode_t mode,
                             const struct stat* owner, const ReplaceOptions& options,
                             std::string& error) {
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string temporary =
        (folder / ("." + target.filename().string() + ".armlint-XXXXXX")).string();
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0) {
        error = std::strerror(errno);
        return false;
    }
    // The owner is kept when the file system lets us (as root, or when it is ours anyway).
    if (owner != nullptr && ::fchown(fd, owner->st_uid, owner->st_gid) != 0) {
        // Not fatal: the mode below is what matters for a text file.
    }
    bool ok = ::fchmod(fd, mode) == 0 && write_all(fd, text) && ::fsync(fd) == 0;
    int saved = errno;
    ok = ::close(fd) == 0 && ok;
    if (ok && renamed(temporary, target.string(), options) == 0) {
        // The rename itself reaches the disk with the folder's entry.
        if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dir >= 0) {
            ::fsync(dir);
            ::close(dir);
        }
        return true;
    }
    if (ok) saved = errno;
    error = std::strerror(saved);
    ::unlink(temporary.c_str());
    return false;
}

}  // namespace

bool replace_file(const std::string& path, const std::string& text, std::string& error,
                  const ReplaceOptions& options) {
    std::error_code ec;
    const fs::path target = fs::canonical(path, ec);
    if (ec) {
        error = ec.message();
        return false;
    }
    struct stat original;
    if (::stat(target.c_str(), &original) != 0) {
        error = std::strerror(errno);
        return false;
    }
    return write_through_temporary(target, text, original.st_mode & 07777, &original, options,
                                   error);
}

bool write_new_file(const std::string& path, const std::string& text, unsigned mode,
                    std::string& error, const ReplaceOptions& options) {
    return write_through_temporary(fs::path(path), text, static_cast<mode_t>(mode), nullptr,
                                   options, error);
}

}  // namespace armlint::fix
