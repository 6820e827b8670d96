#include "render/model_resolve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "armlint/check.hpp"
#include "pack/parent_chain.hpp"
#include "pack/resource_location.hpp"

namespace armlint::render {

namespace {

// Vanilla follows at most as many parents as there are; a cycle is a load error there. Bound it.
constexpr std::size_t kMaxParents = 64;

// One model file as pictures need it: its parent and its geometry.
struct ModelFile {
    std::optional<std::string> parent;
    ModelGeometry geometry;
};

struct ModelRead {
    std::optional<ModelFile> model;
    std::string error;  // why there is none: `path:line:column: message`
};

// A model file read by the model kind's walker, as `check` reads it. It is drawn unless its
// top-level object cannot be read to its end; the error says why, in the checker's words.
ModelRead read_model(const std::string& path, std::string bytes) {
    MemorySource source(path, std::move(bytes));
    CheckOptions options;
    options.build_model_geometry = true;
    FileCheck check = check_file(source, FileKind::block_model, options);
    if (check.model_geometry) {
        return {ModelFile{check.facts.model().parent, std::move(*check.model_geometry)}, ""};
    }
    Tally tally;
    std::vector<Diagnostic> found = take_in_file_order(check.sink, tally);
    // What stopped the reading (the other errors, a trailing comma, say, do not).
    const auto stop = std::find_if(found.begin(), found.end(), [](const Diagnostic& d) {
        return d.rule == RuleId::not_json || d.rule == RuleId::empty_document ||
               d.rule == RuleId::top_level_not_object;
    });
    if (stop == found.end()) return {std::nullopt, path + ": cannot be read as a model"};
    std::vector<Diagnostic> reason{std::move(*stop)};
    locate(source, reason);
    const Position at = reason.front().location.start;
    return {std::nullopt,
            fmt::format("{}:{}:{}: {}", path, at.line, at.column, reason.front().message)};
}

void merge_textures(ResolvedModel& resolved, const ModelFile& file) {
    for (const auto& [variable, value] : file.geometry.textures) {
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

// The parent chain as pictures read it: files found in the pack, then in the other roots; every
// model on the chain adds the texture variables its child did not have, and the first non-empty
// `elements` on the way up are the model's. `file` is the model read last.
struct PictureWalk {
    ResolvedModel& resolved;
    const std::string& pack_root;
    const std::vector<std::string>& other_roots;
    const ReadFile& read_file;
    ModelFile file;
    bool at_model = true;               // the walk starts at the model itself
    std::string found_bytes{};          // of the parent found last
    std::vector<std::string> looked{};  // the paths tried for it

    bool read(const std::string& path) {
        if (std::exchange(at_model, false)) return true;  // resolve_model has read the model
        ModelRead parsed = read_model(path, std::move(found_bytes));
        if (!parsed.model) {
            resolved.notes.push_back("parent " + parsed.error);
            return false;
        }
        resolved.chain.push_back(path);
        merge_textures(resolved, *parsed.model);
        if (resolved.elements_file.empty() && !parsed.model->geometry.elements.empty()) {
            resolved.elements = parsed.model->geometry.elements;
            resolved.elements_file = path;
        }
        file = std::move(*parsed.model);
        return true;
    }
    bool done(const std::string&) const {
        return !file.parent || resolved.chain.size() >= kMaxParents;
    }
    std::string parent(const std::string&) const { return *file.parent; }
    std::optional<std::string> find(const std::string&, const std::string& parent) {
        looked.clear();
        auto found = find_parent(parent, pack_root, other_roots, read_file, looked);
        if (!found) return std::nullopt;
        found_bytes = std::move(found->second);
        return std::move(found->first);
    }
};

// Reads the parent chain after `file`, filling what the child did not have.
void follow_parents(ResolvedModel& resolved, ModelFile file, const std::string& pack_root,
                    const std::vector<std::string>& other_roots, const ReadFile& read_file) {
    const auto stop_unresolved = [&](const std::string& parent, bool builtin) {
        if (!resolved.elements_file.empty()) return;
        resolved.unresolved_parent = parent;
        resolved.unresolved_builtin = builtin;
    };
    PictureWalk walk{.resolved = resolved,
                     .pack_root = pack_root,
                     .other_roots = other_roots,
                     .read_file = read_file,
                     .file = std::move(file)};
    const std::string model_path = resolved.chain.front();  // the walk adds to the chain
    std::string last;
    const pack::ChainEnd end = pack::follow_parent_chain(model_path, walk, last);
    if (end == pack::ChainEnd::done || end == pack::ChainEnd::unreadable) return;
    const std::string parent = *walk.file.parent;
    if (end == pack::ChainEnd::builtin) {
        resolved.notes.push_back("parent `" + parent + "` is built into the game (no elements)");
        stop_unresolved(parent, true);
    } else if (end == pack::ChainEnd::outside) {
        const std::vector<std::string>& looked = walk.looked;
        resolved.notes.push_back(
            "parent `" + parent + "` is outside the pack (" + listed(looked) +
            (looked.size() == 1 ? " not found" : ": none found") +
            (resolved.elements_file.empty()
                 ? "): its elements are unknown here; give the folder that holds it with "
                   "--assets DIR"
                 : "): it contributes nothing here"));
        stop_unresolved(parent, false);
    } else {
        resolved.notes.push_back("parent `" + parent + "` makes a cycle; vanilla fails to load it");
    }
}

}  // namespace

ModelResolution resolve_model(const std::string& model_path, const std::string& pack_root,
                              const ReadFile& read_file,
                              const std::vector<std::string>& other_roots) {
    const std::optional<std::string> bytes = read_file(model_path);
    if (!bytes) return {std::nullopt, "cannot read " + model_path};
    ModelRead parsed = read_model(model_path, *bytes);
    if (!parsed.model) return {std::nullopt, parsed.error};
    ResolvedModel resolved;
    resolved.chain.push_back(model_path);
    for (const std::string& problem : parsed.model->geometry.problems)
        resolved.notes.push_back(model_path + ": " + problem);
    merge_textures(resolved, *parsed.model);
    if (!parsed.model->geometry.elements.empty()) {
        resolved.elements = parsed.model->geometry.elements;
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
