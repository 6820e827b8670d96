#include "kinds/registry.hpp"

#include <algorithm>
#include <array>

#include "armlint/schema.hpp"
#include "kinds/armature/check.hpp"
#include "kinds/model/check.hpp"
#include "kinds/state_machine/check.hpp"

namespace armlint::kinds {

namespace {

constexpr std::array kKinds = {
    Kind{FileKind::armature, "armature", "armatures", "armature", true, true, armature::check,
         armature_schema},
    Kind{FileKind::state_machine, "animation state machine", "asms", "state machine", false, true,
         machine::check, nullptr},
    Kind{FileKind::block_model, "block model", "models", "model", true, false, model::check,
         nullptr},
};

}  // namespace

std::span<const Kind> all_kinds() {
    return kKinds;
}

const Kind& kind_info(FileKind id) {
    return *std::find_if(kKinds.begin(), kKinds.end(), [&](const Kind& k) { return k.id == id; });
}

const Kind* kind_of_folder(std::string_view folder) {
    const auto it = std::find_if(kKinds.begin(), kKinds.end(),
                                 [&](const Kind& k) { return k.folder == folder; });
    return it == kKinds.end() ? nullptr : &*it;
}

}  // namespace armlint::kinds
