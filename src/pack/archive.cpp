#include "pack/archive.hpp"

#include <fmt/format.h>
#include <zip.h>

#include "pack/shared_library.hpp"

namespace armlint {

namespace {

// The libzip functions armlint calls, typed from libzip's own header.
struct ZipApi {
    std::unique_ptr<SharedLibrary> library;
    decltype(zip_open)* open = nullptr;
    decltype(zip_discard)* discard = nullptr;
    decltype(zip_get_num_entries)* count = nullptr;
    decltype(zip_stat_index)* stat = nullptr;
    decltype(zip_fopen_index)* fopen = nullptr;
    decltype(zip_fread)* fread = nullptr;
    decltype(zip_fclose)* fclose = nullptr;
    decltype(zip_strerror)* strerror = nullptr;
    decltype(zip_error_init_with_code)* error_init = nullptr;
    decltype(zip_error_strerror)* error_text = nullptr;
    decltype(zip_error_fini)* error_fini = nullptr;

    bool complete() const {
        return open && discard && count && stat && fopen && fread && fclose && strerror &&
               error_init && error_text && error_fini;
    }
};

const ZipApi* load_zip(std::string& problem) {
    static std::string load_problem;
    static const ZipApi* api = []() -> const ZipApi* {
        static ZipApi z;
        z.library = SharedLibrary::open(ARMLINT_LIBZIP_SONAME, load_problem);
        if (!z.library) return nullptr;
        const SharedLibrary& lib = *z.library;
        z.open = lib.function<decltype(zip_open)>("zip_open");
        z.discard = lib.function<decltype(zip_discard)>("zip_discard");
        z.count = lib.function<decltype(zip_get_num_entries)>("zip_get_num_entries");
        z.stat = lib.function<decltype(zip_stat_index)>("zip_stat_index");
        z.fopen = lib.function<decltype(zip_fopen_index)>("zip_fopen_index");
        z.fread = lib.function<decltype(zip_fread)>("zip_fread");
        z.fclose = lib.function<decltype(zip_fclose)>("zip_fclose");
        z.strerror = lib.function<decltype(zip_strerror)>("zip_strerror");
        z.error_init = lib.function<decltype(zip_error_init_with_code)>("zip_error_init_with_code");
        z.error_text = lib.function<decltype(zip_error_strerror)>("zip_error_strerror");
        z.error_fini = lib.function<decltype(zip_error_fini)>("zip_error_fini");
        if (!z.complete()) {
            load_problem = std::string(ARMLINT_LIBZIP_SONAME) + " lacks a function armlint needs";
            return nullptr;
        }
        return &z;
    }();
    if (api == nullptr) problem = "cannot read archives: " + load_problem;
    return api;
}

const ZipApi& zip_api() {
    std::string ignored;
    return *load_zip(ignored);  // only called once an Archive exists, so it loaded
}

// A member name that would leave the archive's folder when extracted, or names no place.
bool escapes(const std::string& name) {
    if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos) return true;
    std::size_t start = 0;
    while (start <= name.size()) {
        const std::size_t slash = std::min(name.find('/', start), name.size());
        if (name.compare(start, slash - start, "..") == 0 && slash - start == 2) return true;
        start = slash + 1;
    }
    return false;
}

}  // namespace

std::unique_ptr<Archive> Archive::open(const std::string& path, const ArchiveLimits& limits,
                                       std::string& error) {
    const ZipApi* z = load_zip(error);
    if (z == nullptr) return nullptr;
    int code = 0;
    zip_t* handle = z->open(path.c_str(), ZIP_RDONLY, &code);
    if (handle == nullptr) {
        zip_error_t e;
        z->error_init(&e, code);
        error = fmt::format("not a readable archive ({})", z->error_text(&e));
        z->error_fini(&e);
        return nullptr;
    }
    std::unique_ptr<Archive> archive(new Archive(handle, limits));
    archive->list();
    return archive;
}

Archive::~Archive() {
    zip_api().discard(static_cast<zip_t*>(handle_));
}

void Archive::list() {
    const ZipApi& z = zip_api();
    zip_t* handle = static_cast<zip_t*>(handle_);
    const zip_int64_t count = z.count(handle, 0);
    for (zip_int64_t i = 0; i < count; ++i) {
        zip_stat_t st;
        if (z.stat(handle, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW, &st) != 0 ||
            !(st.valid & ZIP_STAT_NAME)) {
            continue;
        }
        ArchiveMember m;
        m.index = static_cast<std::uint64_t>(i);
        m.name = st.name;
        if (m.name.ends_with('/')) continue;  // a folder entry
        m.size = (st.valid & ZIP_STAT_SIZE) ? st.size : 0;
        m.compressed_size = (st.valid & ZIP_STAT_COMP_SIZE) ? st.comp_size : 0;
        if (escapes(m.name)) {
            m.refused = "its name leaves the archive (an absolute path or `..`)";
        } else if (m.size > limits_.max_member_size) {
            m.refused = fmt::format("{} bytes uncompressed, more than --max-file-size {}", m.size,
                                    limits_.max_member_size);
        } else if (m.size > limits_.min_bomb_size &&
                   m.size / std::max<std::uint64_t>(m.compressed_size, 1) >
                       limits_.max_compression_ratio) {
            m.refused = fmt::format("{} bytes compressed {}:1, more than {}:1 (an archive bomb?)",
                                    m.size, m.size / std::max<std::uint64_t>(m.compressed_size, 1),
                                    limits_.max_compression_ratio);
        }
        by_name_.emplace(m.name, members_.size());  // the first of two same-named members wins
        members_.push_back(std::move(m));
    }
}

const ArchiveMember* Archive::find(const std::string& name) const {
    const auto it = by_name_.find(name);
    return it == by_name_.end() ? nullptr : &members_[it->second];
}

std::optional<std::string> Archive::read(const ArchiveMember& member, std::string& error) {
    if (!member.refused.empty()) {
        error = member.refused;
        return std::nullopt;
    }
    const ZipApi& z = zip_api();
    zip_t* handle = static_cast<zip_t*>(handle_);
    zip_file_t* file = z.fopen(handle, member.index, 0);
    if (file == nullptr) {
        error = fmt::format("cannot read it from the archive ({})", z.strerror(handle));
        return std::nullopt;
    }
    // The recorded size is the limit: a member that inflates past it is corrupt or hostile.
    std::string bytes(member.size, '\0');
    zip_int64_t got = z.fread(file, bytes.data(), bytes.size());
    char extra = 0;
    const bool longer =
        got == static_cast<zip_int64_t>(bytes.size()) && z.fread(file, &extra, 1) > 0;
    z.fclose(file);
    if (got < 0 || longer || static_cast<std::uint64_t>(got) != member.size) {
        error = got < 0 ? fmt::format("cannot inflate it ({})", z.strerror(handle))
                        : "it does not inflate to the size the archive records";
        return std::nullopt;
    }
    return bytes;
}

std::string member_display_name(const std::string& archive_display, const std::string& member) {
    return archive_display + "!/" + member;
}

bool is_archive_path(const std::string& path) {
    return path.ends_with(".jar") || path.ends_with(".zip");
}

}  // namespace armlint
