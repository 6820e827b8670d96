#include "cli/sample_elements.hpp"

#include <fmt/format.h>

#include "armlint/evaluate.hpp"
#include "armlint/plural.hpp"
#include "cli/render_io.hpp"
#include "pack/input_path.hpp"
#include "pack/resource_location.hpp"
#include "render/model_resolve.hpp"

namespace armlint::cli {

ModelElements model_elements(const std::string& armature_path) {
    ModelElements out;
    std::optional<std::string> model =
        pack::model_path_for_armature(real_input_path(armature_path));
    if (!model) {
        out.why_unknown =
            "the armature is not at assets/<modid>/armatures/<path>.json, so its "
            "model is unknown";
        return out;
    }
    out.model = shown_from_working_folder(*model);
    const auto model_file = pack::split_asset_path(*model, "models", ".json");
    const auto read = [](const std::string& path) {
        std::string error;
        return read_input_path(path, kMaxPictureInput, error);
    };
    const render::ModelResolution resolution =
        render::resolve_model(*model, model_file ? model_file->pack_root : "", read);
    if (!resolution.model) {
        out.why_unknown = "there is no readable model " + out.model;
        return out;
    }
    if (resolution.model->elements_file.empty()) {
        out.why_unknown = "the elements of " + out.model + " come from outside the pack";
        for (const std::string& note : resolution.model->notes)
            out.why_unknown += "; " + note;
        return out;
    }
    out.count = resolution.model->elements.size();
    return out;
}

void note_element_indices(const Armature& armature, const ModelElements& elements) {
    if (!elements.count) {
        print_note("the element indices are the armature's, not checked against a model: " +
                   elements.why_unknown);
        return;
    }
    const std::size_t n = *elements.count;
    for (std::int32_t index : element_indices(armature)) {
        if (index >= 0 && static_cast<std::size_t>(index) < n) continue;
        print_note(fmt::format(
            "element {} is not in the model {}, which has {}{}: Forge never asks for it, so it "
            "is not shown (check reports M602)",
            index, elements.model, counted(n, "element"),
            n == 0 ? "" : fmt::format(" (0-{})", n - 1)));
    }
}

}  // namespace armlint::cli
