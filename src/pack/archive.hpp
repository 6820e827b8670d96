// A mod's .jar or a resource pack's .zip, read in place with libzip (opened at run time, see
// shared_library.hpp): its member list, and one member's bytes at a time. Hostile archives are
// refused member by member with a reason, never with a crash or an unbounded allocation.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace armlint {

// What armlint accepts of one archive member before reading it.
struct ArchiveLimits {
    std::uint64_t max_member_size = 64ull << 20;  // --max-file-size (uncompressed)
    // A member is a zip bomb when it inflates past both (an ordinary armature of repeated
    // samples compresses over 100:1, but is small).
    std::uint64_t max_compression_ratio = 100;  // uncompressed / compressed
    std::uint64_t min_bomb_size = 16ull << 20;  // bytes uncompressed
};

struct ArchiveMember {
    std::uint64_t index = 0;
    std::string name;  // as stored, '/'-separated
    std::uint64_t size = 0;
    std::uint64_t compressed_size = 0;
    // Why this member is not read (too big, a bomb, a name that climbs out with ".."); empty
    // when it may be.
    std::string refused;
};

class Archive {
  public:
    // Opens `path`; nullptr and `error` when libzip cannot be loaded or the file is not an
    // archive it can read.
    static std::unique_ptr<Archive> open(const std::string& path, const ArchiveLimits& limits,
                                         std::string& error);
    ~Archive();
    Archive(const Archive&) = delete;
    Archive& operator=(const Archive&) = delete;

    // Every member, with `refused` set where the limits say no.
    const std::vector<ArchiveMember>& members() const { return members_; }
    const ArchiveMember* find(const std::string& name) const;
    // The member's bytes (at most the limit: a member that inflates past its recorded size is
    // cut there and refused); nullopt and `error` when it cannot be read.
    std::optional<std::string> read(const ArchiveMember& member, std::string& error);

  private:
    Archive(void* handle, const ArchiveLimits& limits) : handle_(handle), limits_(limits) {}
    void list();
    void* handle_;
    ArchiveLimits limits_;
    std::vector<ArchiveMember> members_;
    std::unordered_map<std::string, std::size_t> by_name_;  // member name -> index in members_
};

// "mod.jar!/assets/x/armatures/a.json": how messages name an archive member.
std::string member_display_name(const std::string& archive_display, const std::string& member);

bool is_archive_path(const std::string& path);  // ends with .jar or .zip

}  // namespace armlint
