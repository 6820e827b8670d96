#include "pack/dependents.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "kinds/registry.hpp"
#include "pack/model_rules.hpp"
#include "pack/parent_chain.hpp"

namespace armlint::pack {

namespace {

using Target = std::pair<std::string, ResourceLocation>;  // tree, location

struct TargetLess {
    bool operator()(const Target& a, const Target& b) const {
        return std::tie(a.first, a.second.domain, a.second.path) <
               std::tie(b.first, b.second.domain, b.second.path);
    }
};

bool is_model(const PackEntry& e) {
    return e.asset.folder == "models";
}
bool is_armature_file(const PackEntry& e) {
    return e.asset.folder == "armatures" && e.facts && e.facts->kind == FileKind::armature;
}

// Whether the model chain that starts at `model` reaches one of `wanted`.
struct ReachWalk {
    PackIndex& index;
    const std::set<const PackEntry*>& wanted;
    const FactsOf& read_facts;
    const FileFacts* facts = nullptr;  // of the model read last
    bool reached = false;

    bool read(PackEntry* model) {
        if (wanted.count(model)) return reached = true;
        facts = read_facts(*model);
        return facts != nullptr && facts->model().problem.empty();
    }
    bool done(PackEntry*) const { return reached || !facts->model().parent; }
    std::string parent(PackEntry*) const { return *facts->model().parent; }
    std::optional<PackEntry*> find(PackEntry* model, const std::string&) const {
        if (PackEntry* p = parent_of(index, *model, *facts)) return p;
        return std::nullopt;
    }
};

bool chain_reaches(PackIndex& index, PackEntry* model, const std::set<const PackEntry*>& wanted,
                   const FactsOf& read) {
    ReachWalk walk{.index = index, .wanted = wanted, .read_facts = read};
    PackEntry* last = nullptr;
    follow_parent_chain(model, walk, last);
    return walk.reached;
}

}  // namespace

std::vector<PackEntry*> dependents_of(PackIndex& index, const std::vector<PackEntry*>& named,
                                      const FactsOf& read_quietly,
                                      const IsStateMachine& is_state_machine) {
    std::set<const PackEntry*> taken(named.begin(), named.end());
    std::set<std::string> trees;
    std::set<const PackEntry*> named_models;
    std::set<Target, TargetLess> targets;
    for (PackEntry* e : named) {
        trees.insert(e->tree);
        if (is_model(*e)) named_models.insert(e);
        if (is_model(*e) || e->asset.folder == "armatures") {
            targets.insert({e->tree, e->asset.location});
        }
    }
    std::vector<PackEntry*> out;
    auto take = [&](PackEntry* e) {
        if (taken.insert(e).second) out.push_back(e);
    };
    for (const std::string& tree : trees) {
        const std::vector<PackEntry*> files = index.entries_in(tree);
        if (!named_models.empty()) {
            for (PackEntry* a : files) {
                if (a->asset.folder != "armatures" || taken.count(a)) continue;
                if (read_quietly(*a) == nullptr || !is_armature_file(*a)) continue;
                PackEntry* model = index.find(tree, "models", a->asset.location);
                if (model && chain_reaches(index, model, named_models, read_quietly)) {
                    take(a);
                    targets.insert({tree, a->asset.location});
                }
            }
        }
        if (targets.empty()) continue;
        for (PackEntry* s : files) {
            if (is_model(*s) || taken.count(s)) continue;
            if (s->facts == nullptr && !is_state_machine(*s)) continue;
            const FileFacts* facts = read_quietly(*s);
            if (facts == nullptr || facts->kind != FileKind::state_machine) continue;
            for (const StateMachineFacts::ModelClip& clip : facts->state_machine().model_clips) {
                if (targets.count({tree, parse_resource_location(clip.location)})) {
                    take(s);
                    break;
                }
            }
        }
    }
    return out;
}

std::vector<std::string_view> dependent_folders(const std::vector<PackEntry*>& named) {
    const auto any = [&](bool (*test)(const PackEntry&)) {
        return std::any_of(named.begin(), named.end(),
                           [&](const PackEntry* e) { return test(*e); });
    };
    const bool model = any(is_model);
    // An ASM's own references are read by the ASM rules: it depends on nothing listed here.
    if (!model && !any([](const PackEntry& e) { return e.asset.folder == "armatures"; })) {
        return {};
    }
    std::vector<std::string_view> folders;
    for (const kinds::Kind& kind : kinds::all_kinds()) {
        if (kind.folder != "models" || model) folders.push_back(kind.folder);
    }
    return folders;
}

}  // namespace armlint::pack
