#include "cli/replace_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace armlint::cli {

namespace fs = std::filesystem;

namespace {

bool write_all(int fd, const std::string& text) {
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        written += static_cast<std::size_t>(n);
    }
    return true;
}

int renamed(const std::string& from, const std::string& to) {
    if (std::getenv("ARMLINT_TEST_FAIL_RENAME") != nullptr) {
        errno = EIO;
        return -1;
    }
    return ::rename(from.c_str(), to.c_str());
}

}  // namespace

bool replace_file(const std::string& path, const std::string& text, std::string& error) {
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
    std::string temporary =
        (target.parent_path() / ("." + target.filename().string() + ".armlint-XXXXXX")).string();
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0) {
        error = std::strerror(errno);
        return false;
    }
    // The owner is kept when the file system lets us (as root, or when it is ours anyway).
    if (::fchown(fd, original.st_uid, original.st_gid) != 0) {
        // Not fatal: the mode below is what matters for a text file.
    }
    bool ok =
        ::fchmod(fd, original.st_mode & 07777) == 0 && write_all(fd, text) && ::fsync(fd) == 0;
    int saved = errno;
    ok = ::close(fd) == 0 && ok;
    if (ok && renamed(temporary, target.string()) == 0) {
        if (const int dir = ::open(target.parent_path().c_str(), O_RDONLY | O_DIRECTORY);
            dir >= 0) {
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

}  // namespace armlint::cli
