// The armatures of an ASM's model clip references, read from disk the way Forge finds them
// (asm-behaviour.md §1): `ns:P` is the model assets/ns/models/P.json and the armature
// assets/ns/armatures/P.json of the ASM's pack. Each location is read once.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "armlint/armature.hpp"

namespace armlint::pack {

class ModelArmatures {
  public:
    // `pack_root`: the ASM's pack (pack_root_of), nothing when it is not in one. An armature in
    // a jar (or a pipe) is read up to `max_bytes`.
    ModelArmatures(std::optional<std::string> pack_root, std::uint64_t max_bytes)
        : pack_root_(std::move(pack_root)), max_bytes_(max_bytes) {}

    // The armature Forge plays for `location`, or nullptr when it finds none.
    const Armature* find(const std::string& location);

    // The armature file read for `location` (after find), as a path.
    std::string armature_file(const std::string& location) const;

    // Why Forge plays the identity clip for `location@clip` (after find), one sentence.
    std::string missing_note(const std::string& location, const std::string& clip) const;

  private:
    struct Entry {
        std::string armature_file;
        std::string forge_location;  // "ns:path" as Forge prints it
        std::string missing;         // why there is no armature; empty when found
        std::optional<Armature> armature;
    };
    Entry load(const std::string& location) const;

    std::optional<std::string> pack_root_;
    std::uint64_t max_bytes_;
    std::map<std::string, Entry> entries_;
};

}  // namespace armlint::pack
