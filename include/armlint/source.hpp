// Where the bytes of one file come from. The checker reads a Source once, front to back, in
// fixed-size chunks; the locator reads it again (random access) only when there are diagnostics
// to place, so memory never grows with the file's size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace armlint {

class Source {
  public:
    virtual ~Source() = default;
    // The name used in messages: the path as given, or --stdin-filename.
    const std::string& name() const { return name_; }
    // Reads up to `size` bytes at `offset`; returns how many were read (0 at the end).
    virtual std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) = 0;
    // Why what was read cannot be trusted (a read failed, the file changed while it was
    // read); empty when it can. A source in memory is always whole.
    virtual std::string read_problem() const { return {}; }
    // The whole file's bytes when the source holds them in memory (a small file, once read),
    // given away: the locator places diagnostics in them without opening the file again.
    // Nothing otherwise. The source reads nothing after.
    virtual std::optional<std::string> release_bytes() { return std::nullopt; }

  protected:
    explicit Source(std::string name) : name_(std::move(name)) {}

  private:
    std::string name_;
};

// Bytes held in memory: standard input (it cannot be read twice) and tests.
class MemorySource final : public Source {
  public:
    MemorySource(std::string name, std::string bytes)
        : Source(std::move(name)), bytes_(std::move(bytes)) {}
    std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) override;
    const std::string& bytes() const { return bytes_; }

  private:
    std::string bytes_;
};

// A file on disk, read with pread.
class FileSource final : public Source {
  public:
    // Returns nullptr and sets `error` when the file cannot be opened.
    static std::unique_ptr<FileSource> open(const std::string& path, std::string& error);
    ~FileSource() override;
    FileSource(const FileSource&) = delete;
    FileSource& operator=(const FileSource&) = delete;
    std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) override;
    bool failed() const { return failed_; }
    const std::string& error() const { return error_; }
    // Whether the file's size or modification time is not what it was when it was opened:
    // something wrote to it while it was read, and what was read may be half of each.
    bool changed() const;
    std::string read_problem() const override;
    std::optional<std::string> release_bytes() override;

  private:
    struct Version {
        std::uint64_t size = 0;
        std::int64_t seconds = 0;
        std::int64_t nanoseconds = 0;
        bool regular = false;  // a regular file: its size is what a read finds
    };
    // A regular file up to this size is read whole, once, on its first read: the sniff of its
    // kind, its check and the placing of its diagnostics then cost one pread in all.
    static constexpr std::uint64_t kReadWholeBelow = 1 << 16;
    FileSource(std::string name, int fd) : Source(std::move(name)), fd_(fd) {}
    Version version() const;
    std::size_t read_from_disk(std::size_t offset, char* buffer, std::size_t size);
    int fd_;
    Version opened_;
    std::optional<std::string> whole_;  // a small file's bytes, once read
    bool released_ = false;             // whole_ was given away (release_bytes)
    bool failed_ = false;
    std::string error_;
};

// Reads a stdio stream (standard input) into memory, all of it or its first `limit` bytes: a
// stream has no size to check first, and may never end.
std::unique_ptr<MemorySource> read_stream(std::FILE* stream, std::string name,
                                          std::size_t limit = SIZE_MAX);

}  // namespace armlint
