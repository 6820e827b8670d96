// A model as vanilla bakes it: its elements (its own non-empty list, otherwise its parent's,
// recursively: ModelBlock.getElements) and its texture variables (the child's entry wins, `#`
// references resolved from the top of the chain: ModelBlock.resolveTextureName). Parents are
// followed within one pack, then in the other pack roots given (`--assets`), in order; the
// caller supplies the file reading.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "armlint/block_model.hpp"

namespace armlint::render {

// The bytes of a file, or nothing when it does not exist or cannot be read.
using ReadFile = std::function<std::optional<std::string>(const std::string& path)>;

struct ResolvedModel {
    std::vector<std::string> chain;  // model files read, the model first
    std::vector<ModelElement> elements;
    std::string elements_file;  // where the elements came from (empty: none found)
    std::vector<std::pair<std::string, std::string>> textures;  // variable -> value, merged
    std::vector<std::string> notes;  // parents outside the pack, vanilla's objections, ...
    // The parent the chain stopped at without finding elements: one no root has, or a
    // builtin/ one. Empty when the elements are known (found, or the chain has no parent).
    std::string unresolved_parent;
    bool unresolved_builtin = false;  // the parent is code (builtin/), not a file
};

struct ModelResolution {
    std::optional<ResolvedModel> model;
    std::string error;  // the model file itself is missing or not JSON
};

// `other_roots`: more pack roots (each empty or ending with '/') searched for a parent the pack
// does not have.
ModelResolution resolve_model(const std::string& model_path, const std::string& pack_root,
                              const ReadFile& read_file,
                              const std::vector<std::string>& other_roots = {});

// The texture location a face's variable ends at ("ns:path" or "path"), or nothing when the
// chain does not define it (vanilla then draws the missing texture).
std::optional<std::string> resolve_texture(const ResolvedModel& model, std::string variable);

}  // namespace armlint::render
