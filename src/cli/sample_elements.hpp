// How many elements the model of a sampled armature has, so that `sample --elements` shows the
// elements Forge asks the armature about and says which indices name none.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "armlint/armature.hpp"

namespace armlint::cli {

struct ModelElements {
    std::optional<std::size_t> count;  // nothing: not known (why_unknown says why)
    std::string model;                 // the model file the count comes from
    std::string why_unknown;
};

// The model Forge reads for the armature at `armature_path` (models/<P>.json for
// armatures/<P>.json, parents followed within the pack), and its element count.
ModelElements model_elements(const std::string& armature_path);

// Notes on standard error: each index of the armature past the model's elements, or why the
// indices were not checked against a model.
void note_element_indices(const Armature& armature, const ModelElements& elements);

}  // namespace armlint::cli
