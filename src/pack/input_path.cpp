#include "pack/input_path.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "pack/archive.hpp"

namespace armlint {

namespace fs = std::filesystem;

std::string real_path(const std::string& path) {
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    if (ec) absolute = path;
    // weakly_canonical resolves the links of the part that exists; /dev/fd/63 resolves to
    // "pipe:[…]", which is no path: such a name is kept as written.
    fs::path resolved = fs::weakly_canonical(absolute, ec);
    if (ec || !resolved.is_absolute()) resolved = absolute.lexically_normal();
    std::string out = resolved.generic_string();
    if (out.size() > 1 && out.ends_with('/')) out.pop_back();
    return out;
}

std::optional<MemberPath> split_member_path(const std::string& path) {
    for (std::size_t at = path.find("!/"); at != std::string::npos; at = path.find("!/", at + 1)) {
        const std::string archive = path.substr(0, at);
        std::error_code ec;
        if (is_archive_path(archive) && fs::is_regular_file(archive, ec)) {
            return MemberPath{archive, path.substr(at + 2)};
        }
    }
    return std::nullopt;
}

bool is_stream_path(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return false;
    return S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode) || S_ISSOCK(st.st_mode);
}

namespace {

std::unique_ptr<Source> read_member(const MemberPath& m, const std::string& name,
                                    std::uint64_t max_size, std::string& error) {
    std::unique_ptr<Archive> archive = Archive::open(m.archive, {max_size}, error);
    if (!archive) return nullptr;
    const ArchiveMember* member = archive->find(m.member);
    if (member == nullptr) {
        error = "the archive has no member " + m.member;
        return nullptr;
    }
    std::optional<std::string> bytes = archive->read(*member, error);
    if (!bytes) return nullptr;
    return std::make_unique<MemorySource>(name, std::move(*bytes));
}

std::unique_ptr<Source> read_whole_stream(const std::string& path, std::uint64_t max_size,
                                          std::string& error) {
    std::FILE* stream = std::fopen(path.c_str(), "rb");
    if (stream == nullptr) {
        error = std::strerror(errno);
        return nullptr;
    }
    std::unique_ptr<MemorySource> source = read_stream(stream, path, max_size + 1);
    std::fclose(stream);
    if (source->bytes().size() > max_size) {
        error = fmt::format("more than --max-file-size {} bytes (read no further)", max_size);
        return nullptr;
    }
    return source;
}

}  // namespace

std::string real_input_path(const std::string& path) {
    if (std::optional<MemberPath> member = split_member_path(path)) {
        return real_path(member->archive) + "!/" + member->member;
    }
    return real_path(path);
}

std::string shown_from_working_folder(const std::string& real) {
    std::error_code ec;
    const std::string cwd = fs::current_path(ec).generic_string() + "/";
    return !ec && real.starts_with(cwd) && real.size() > cwd.size() ? real.substr(cwd.size())
                                                                    : real;
}

std::optional<std::string> read_input_path(const std::string& path, std::uint64_t max_size,
                                           std::string& error) {
    std::unique_ptr<Source> source = open_input_path(path, max_size, error);
    if (!source) return std::nullopt;
    std::string bytes;
    char chunk[1 << 16];
    for (std::size_t n; (n = source->read_at(bytes.size(), chunk, sizeof chunk)) > 0;) {
        bytes.append(chunk, n);
        if (bytes.size() > max_size) {
            error = fmt::format("more than {} bytes", max_size);
            return std::nullopt;
        }
    }
    return bytes;
}

bool input_path_exists(const std::string& path) {
    if (std::optional<MemberPath> member = split_member_path(path)) {
        std::string error;
        std::unique_ptr<Archive> archive = Archive::open(member->archive, {}, error);
        return archive && archive->find(member->member) != nullptr;
    }
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::unique_ptr<Source> open_input_path(const std::string& path, std::uint64_t max_size,
                                        std::string& error) {
    if (std::optional<MemberPath> member = split_member_path(path)) {
        return read_member(*member, path, max_size, error);
    }
    if (is_stream_path(path)) return read_whole_stream(path, max_size, error);
    return FileSource::open(path, error);
}

}  // namespace armlint
