#include "armlint/source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace armlint {

namespace {

// read_at over bytes held in memory.
std::size_t copy_out(const std::string& bytes, std::size_t offset, char* buffer, std::size_t size) {
    if (offset >= bytes.size()) return 0;
    const std::size_t n = std::min(size, bytes.size() - offset);
    std::memcpy(buffer, bytes.data() + offset, n);
    return n;
}

}  // namespace

std::size_t MemorySource::read_at(std::size_t offset, char* buffer, std::size_t size) {
    return copy_out(bytes_, offset, buffer, size);
}

std::unique_ptr<FileSource> FileSource::open(const std::string& path, std::string& error) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = std::strerror(errno);
        return nullptr;
    }
    auto source = std::unique_ptr<FileSource>(new FileSource(path, fd));
    source->opened_ = source->version();
    return source;
}

FileSource::Version FileSource::version() const {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) return {};
    return {static_cast<std::uint64_t>(st.st_size), st.st_mtim.tv_sec, st.st_mtim.tv_nsec,
            S_ISREG(st.st_mode)};
}

bool FileSource::changed() const {
    const Version now = version();
    return now.size != opened_.size || now.seconds != opened_.seconds ||
           now.nanoseconds != opened_.nanoseconds;
}

std::string FileSource::read_problem() const {
    if (failed_) return error_;
    // A small file read whole is what one pread found: it changed only if that read did not
    // find the size it was opened with (no second fstat for the thousands of a pack).
    const bool changed_now = whole_ ? whole_->size() != opened_.size : !released_ && changed();
    return changed_now ? "the file changed while it was read" : std::string();
}

std::optional<std::string> FileSource::release_bytes() {
    if (!whole_ || failed_) return std::nullopt;
    std::optional<std::string> out = std::move(whole_);
    whole_.reset();
    released_ = true;
    return out;
}

FileSource::~FileSource() {
    ::close(fd_);
}

std::size_t FileSource::read_at(std::size_t offset, char* buffer, std::size_t size) {
    if (released_) return 0;
    if (opened_.regular && opened_.size < kReadWholeBelow) {
        if (!whole_) {
            // One byte more than the size opened: a file that grew since is read as it is now,
            // and read_problem() says it changed.
            // A regular file's pread returns all it asks for up to the end, so one call does.
            std::string bytes(opened_.size + 1, '\0');
            ssize_t n;
            do {
                n = ::pread(fd_, bytes.data(), bytes.size(), 0);
            } while (n < 0 && errno == EINTR);
            if (n < 0) {
                failed_ = true;
                error_ = std::strerror(errno);
                n = 0;
            }
            bytes.resize(static_cast<std::size_t>(n));
            whole_ = std::move(bytes);
        }
        return copy_out(*whole_, offset, buffer, size);
    }
    return read_from_disk(offset, buffer, size);
}

std::size_t FileSource::read_from_disk(std::size_t offset, char* buffer, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
        ssize_t n = ::pread(fd_, buffer + done, size - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            failed_ = true;
            error_ = std::strerror(errno);
            break;
        }
        if (n == 0) break;
        done += static_cast<std::size_t>(n);
    }
    return done;
}

std::unique_ptr<MemorySource> read_stream(std::FILE* stream, std::string name, std::size_t limit) {
    std::string bytes;
    char chunk[65536];
    std::size_t n;
    while (bytes.size() < limit &&
           (n = std::fread(chunk, 1, std::min(sizeof chunk, limit - bytes.size()), stream)) > 0)
        bytes.append(chunk, n);
    return std::make_unique<MemorySource>(std::move(name), std::move(bytes));
}

}  // namespace armlint
