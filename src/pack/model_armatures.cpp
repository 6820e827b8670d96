#include "pack/model_armatures.hpp"

#include <filesystem>

#include "armlint/check.hpp"
#include "armlint/utf8.hpp"
#include "pack/input_path.hpp"
#include "pack/resource_location.hpp"

namespace armlint::pack {

ModelArmatures::Entry ModelArmatures::load(const std::string& location) const {
    Entry entry;
    if (!pack_root_) {
        entry.forge_location = location;
        entry.missing =
            "the ASM is not inside an assets/<namespace>/ folder, so armlint does "
            "not know its pack";
        return entry;
    }
    const auto files = model_clip_files(*pack_root_, location);
    if (!files) {
        entry.forge_location = location;
        entry.missing =
            "the location names no JSON model (a blockstate variant or a builtin "
            "model has no clips)";
        return entry;
    }
    entry.forge_location = to_string(files->location);
    entry.armature_file = files->armature;
    if (!input_path_exists(files->model)) {
        entry.missing = "there is no model " + files->model;
        return entry;
    }
    std::string open_error;
    auto source = open_input_path(files->armature, max_bytes_, open_error);
    if (!source) {
        entry.missing = "there is no armature " + files->armature;
        return entry;
    }
    CheckOptions options;
    options.build_armature = true;
    FileCheck checked = check_source(*source, options);
    if (checked.sink.has_errors() || !checked.armature) {
        entry.missing = "the armature " + files->armature +
                        " has errors (see armlint check); armlint does not play it";
        return entry;
    }
    entry.armature = std::move(checked.armature);
    return entry;
}

const Armature* ModelArmatures::find(const std::string& location) {
    auto it = entries_.find(location);
    if (it == entries_.end()) it = entries_.emplace(location, load(location)).first;
    return it->second.armature ? &*it->second.armature : nullptr;
}

std::string ModelArmatures::armature_file(const std::string& location) const {
    auto it = entries_.find(location);
    return it == entries_.end() ? std::string() : it->second.armature_file;
}

std::string ModelArmatures::missing_note(const std::string& location,
                                         const std::string& clip) const {
    auto it = entries_.find(location);
    if (it == entries_.end()) return "";
    const Entry& entry = it->second;
    std::string why = entry.missing.empty()
                          ? "the armature " + entry.armature_file + " has no clip `" + clip + "`"
                          : entry.missing;
    return printable(location + "@" + clip) + ": " + printable(why) +
           "; Forge logs \"Unable to find clip " + printable(clip) + " in the model " +
           printable(entry.forge_location) + "\" and plays the identity clip there";
}

}  // namespace armlint::pack
