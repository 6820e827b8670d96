#include "render/model_resolve.hpp"

#include <algorithm>
#include <set>

#include "pack/resource_location.hpp"

namespace armlint::render {

namespace {

// Vanilla follows at most as many parents as there are; a cycle is a load error there. Bound it.
constexpr std::size_t kMaxParents = 64;

void merge_textures(ResolvedModel& resolved, const ModelFile& file) {
    for (const auto& [variable, value] : file.textures) {
        const bool known = std::any_of(resolved.textures.begin(), resolved.textures.end(),
                                       [&](const auto& entry) { return entry.first == variable; });
        if (!known) resolved.textures.emplace_back(variable, value);  // the child's wins
    }
}

// Where the parent is: the pack's file, else the first other root that has it. `looked` gets
// every path tried.
std::optional<std::pair<std::string, std::string>> find_parent(
    const std::string& parent, const std::string& pack_root,
    const std::vector<std::string>& other_roots, const ReadFile& read_file,
    std::vector<std::string>& looked) {
    std::vector<std::string> roots{pack_root};
    roots.insert(roots.end(), other_roots.begin(), other_roots.end());
    for (const std::string& root : roots) {
        const std::string path = *pack::parent_model_path(root, parent);
        looked.push_back(path);
        if (std::optional<std::string> bytes = read_file(path)) return std::pair{path, *bytes};
    }
    return std::nullopt;
}

std::string listed(const std::vector<std::string>& paths) {
    std::string out;
    for (const std::string& p : paths)
        out += (out.empty() ? "" : ", ") + p;
    return out;
}

// Reads the parent chain after `file`, filling what the child did not have.
void follow_parents(ResolvedModel& resolved, ModelFile file, const std::string& pack_root,
                    const std::vector<std::string>& other_roots, const ReadFile& read_file) {
    std::set<std::string> seen(resolved.chain.begin(), resolved.chain.end());
    const auto stop_unresolved = [&](const std::string& parent, bool builtin) {
        if (!resolved.elements_file.empty()) return;
        resolved.unresolved_parent = parent;
        resolved.unresolved_builtin = builtin;
    };
    while (file.parent && resolved.chain.size() < kMaxParents) {
        const std::string parent = *file.parent;
        if (!pack::parent_model_path(pack_root, parent)) {
            resolved.notes.push_back("parent `" + parent +
                                     "` is built into the game (no elements)");
            stop_unresolved(parent, true);
            return;
        }
        std::vector<std::string> looked;
        const auto found = find_parent(parent, pack_root, other_roots, read_file, looked);
        if (!found) {
            resolved.notes.push_back(
                "parent `" + parent + "` is outside the pack (" + listed(looked) +
                (looked.size() == 1 ? " not found" : ": none found") +
                (resolved.elements_file.empty()
                     ? "): its elements are unknown here; give the folder that holds it with "
                       "--assets DIR"
                     : "): it contributes nothing here"));
            stop_unresolved(parent, false);
            return;
        }
        const auto& [path, bytes] = *found;
        if (!seen.insert(path).second) {
            resolved.notes.push_back("parent `" + parent +
                                     "` makes a cycle; vanilla fails to load it");
            return;
        }
        ModelParse parsed = parse_model(bytes);
        if (!parsed.model) {
            resolved.notes.push_back("parent " + path + ": " + parsed.error);
            return;
        }
        resolved.chain.push_back(path);
        merge_textures(resolved, *parsed.model);
        if (resolved.elements_file.empty() && !parsed.model->elements.empty()) {
            resolved.elements = parsed.model->elements;
            resolved.elements_file = path;
        }
        file = std::move(*parsed.model);
    }
}

}  // namespace

ModelResolution resolve_model(const std::string& model_path, const std::string& pack_root,
                              const ReadFile& read_file,
                              const std::vector<std::string>& other_roots) {
    const std::optional<std::string> bytes = read_file(model_path);
    if (!bytes) return {std::nullopt, "cannot read " + model_path};
    ModelParse parsed = parse_model(*bytes);
    if (!parsed.model) return {std::nullopt, model_path + ": " + parsed.error};
    ResolvedModel resolved;
    resolved.chain.push_back(model_path);
    for (const std::string& problem : parsed.model->problems)
        resolved.notes.push_back(model_path + ": " + problem);
    merge_textures(resolved, *parsed.model);
    if (!parsed.model->elements.empty()) {
        resolved.elements = parsed.model->elements;
        resolved.elements_file = model_path;
    }
    follow_parents(resolved, std::move(*parsed.model), pack_root, other_roots, read_file);
    return {std::move(resolved), ""};
}

std::optional<std::string> resolve_texture(const ResolvedModel& model, std::string variable) {
    // A `#` chain longer than the map has a cycle (vanilla gives the missing texture).
    for (std::size_t step = 0; step <= model.textures.size(); ++step) {
        auto entry = std::find_if(model.textures.begin(), model.textures.end(),
                                  [&](const auto& e) { return e.first == variable; });
        if (entry == model.textures.end()) return std::nullopt;
        if (entry->second.empty() || entry->second[0] != '#') return entry->second;
        variable = entry->second.substr(1);
    }
    return std::nullopt;
}

}  // namespace armlint::render
