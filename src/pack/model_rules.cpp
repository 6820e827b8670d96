#include "pack/model_rules.hpp"

#include "pack/parent_chain.hpp"
#include "pack/resource_location.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "armlint/plural.hpp"
#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "json/pointer.hpp"
#include "kinds/model/grammar.hpp"

namespace armlint::pack {

namespace {

std::string file_name(std::string_view path) {
    return std::string(path.substr(path.rfind('/') + 1));
}

// A file-level diagnostic points at the first byte.
constexpr Span kFileStart{0, 1, SpanStart::exact};

// The pointer of a model's `parent`, from the model grammar's field table.
std::string parent_pointer() {
    std::string pointer;
    json::append_pointer_token(pointer, model::grammar().key_of(model::id(model::Node::root),
                                                                model::id(model::Node::parent)));
    return pointer;
}

std::string model_name(const PackEntry& model) {
    return "models/" + printable(model.asset.location.path) + ".json";
}

// Where a model without the armature's name could be: the same path in another case, the same
// file name in another folder, or the nearest path.
std::string suggest_model(PackIndex& index, const PackEntry& armature) {
    const auto models = index.in_folder(armature.tree, "models", armature.asset.location.domain);
    const std::string wanted = armature.asset.location.path;
    std::vector<std::string> paths;
    for (const PackEntry* m : models)
        paths.push_back(m->asset.location.path);
    for (const std::string& p : paths) {
        if (lower_ascii(p) == lower_ascii(wanted)) {
            return fmt::format(
                "the model `models/{}.json` differs only in case; rename one of "
                "the two",
                printable(p));
        }
    }
    // A model that already has its own armature is no home for this one: say so rather than
    // suggest a move onto another file.
    const auto has_armature = [&](const std::string& p) {
        return index.find(armature.tree, "armatures", {armature.asset.location.domain, p}) !=
               nullptr;
    };
    const auto taken = [&](const std::string& p) {
        return fmt::format(
            "the model `models/{}.json` already has its armature, `armatures/{}.json`, and Forge "
            "never reads this one: delete it, or add the model `models/{}.json` to play it",
            printable(p), printable(p), printable(wanted));
    };
    for (const std::string& p : paths) {
        if (file_name(p) == file_name(wanted)) {
            if (has_armature(p)) return taken(p);
            return fmt::format(
                "did you mean the model `models/{}.json`? Move the armature to "
                "`armatures/{}.json`",
                printable(p), printable(p));
        }
    }
    std::vector<std::string_view> views(paths.begin(), paths.end());
    if (auto best = closest_name(wanted, views)) {
        const std::string p(*best);
        if (has_armature(p)) return taken(p);
        return fmt::format(
            "did you mean the model `models/{}.json`? Rename the armature to `armatures/{}.json`",
            printable(p), printable(p));
    }
    return {};
}

void report_counted(const PackEntry& armature, const FileFacts& facts, const ElementCount& count,
                    DiagnosticSink& sink) {
    const PackEntry& model = *count.chain.front();
    for (const ArmatureFacts::Joint& joint : facts.armature().joints) {
        for (const ArmatureFacts::ElementIndex& e : joint.elements) {
            if (e.element < 0 || static_cast<std::size_t>(e.element) < count.count) continue;
            DiagnosticBuilder d = sink.diag(RuleId::element_index_past_end, e.span);
            if (!d) continue;
            d.at(e.pointer).says("joint `{}` names element {}, but the model has {}",
                                 shown(joint.name), e.element, counted(count.count, "element"));
            const PackEntry& owner = *count.defined_by;
            const FileFacts& owner_facts = *owner.facts;
            const bool own = &owner == &model;
            const std::string where = own ? "the model" : "its parent " + model_name(owner);
            if (owner_facts.model().has_elements) {
                d->related.push_back(related_in(
                    owner, owner_facts.model().elements_span,
                    fmt::format("{} has {} here", where, counted(count.count, "element"))));
            } else {
                d->related.push_back(
                    related_in(owner, kFileStart, where + " has no `elements` and no parent"));
            }
            d->help = count.count == 0
                          ? "add the model's elements, or delete the joint's index"
                          : fmt::format("the indices of this model are 0 to {}", count.count - 1);
            (void)armature;
        }
    }
}

const ArmatureFacts::ElementIndex* first_index(const FileFacts& facts) {
    for (const ArmatureFacts::Joint& joint : facts.armature().joints) {
        if (!joint.elements.empty()) return &joint.elements.front();
    }
    return nullptr;
}

}  // namespace

PackEntry* parent_of(PackIndex& index, const PackEntry& model, const FileFacts& facts) {
    if (!facts.model().parent) return nullptr;
    const ResourceLocation location = parse_resource_location(*facts.model().parent);
    if (is_builtin(location)) return nullptr;
    if (PackEntry* p = index.find(model.tree, "models", location)) return p;
    for (const std::string& tree : index.extra_trees()) {
        if (PackEntry* p = index.find(tree, "models", location)) return p;
    }
    return nullptr;
}

namespace {

// The element count through the parents: a model's own `elements` count when the list is not
// empty (vanilla takes an empty list as none), else its parent's.
struct ElementCountWalk {
    PackIndex& index;
    const FactsOf& read_facts;
    ElementCount& out;
    const FileFacts* facts = nullptr;  // of the model read last

    bool read(PackEntry* model) {
        out.chain.push_back(model);
        out.stuck = model;
        facts = read_facts(*model);
        return facts != nullptr && facts->model().problem.empty();
    }
    bool done(PackEntry* model) {
        const ModelFacts& m = facts->model();
        if ((m.has_elements && m.element_count > 0) || !m.parent) {
            out.count = m.element_count;
            out.defined_by = model;
            return true;
        }
        return false;
    }
    std::string parent(PackEntry*) const { return *facts->model().parent; }
    std::optional<PackEntry*> find(PackEntry* model, const std::string&) {
        if (PackEntry* p = parent_of(index, *model, *facts)) return p;
        return std::nullopt;
    }
};

}  // namespace

ElementCount count_elements(PackIndex& index, PackEntry& model, const FactsOf& facts_of) {
    ElementCount out;
    ElementCountWalk walk{.index = index, .read_facts = facts_of, .out = out};
    PackEntry* last = nullptr;
    switch (follow_parent_chain(&model, walk, last)) {
        case ChainEnd::done:
            out.outcome = ElementCount::Outcome::known;
            break;
        case ChainEnd::builtin:  // code, not a file: as unknown here as a parent outside the packs
        case ChainEnd::outside:
            out.outcome = ElementCount::Outcome::outside;
            out.outside = walk.parent(last);
            break;
        case ChainEnd::cycle:
            out.chain.push_back(last);
            out.stuck = last;
            out.outcome = ElementCount::Outcome::cycle;
            break;
        case ChainEnd::unreadable:
            out.outcome = ElementCount::Outcome::unreadable;
            break;
    }
    return out;
}

void check_models(PackIndex& index, const FactsOf& read, const SinkOf& sink_of) {
    std::set<const PackEntry*> cycles_reported;
    for (PackEntry* armature : index.entries_of(FileKind::armature)) {
        const FileFacts* facts = armature->facts;
        if (facts == nullptr || facts->kind != FileKind::armature || armature->quiet ||
            armature->asset.folder != "armatures") {
            continue;
        }
        DiagnosticSink& sink = sink_of(armature->id);
        const std::string path = "assets/" + printable(armature->asset.location.domain) +
                                 "/armatures/" + printable(armature->asset.location.path) + ".json";
        if (!forge_can_find(armature->asset)) {
            if (auto d = sink.diag(RuleId::uppercase_path, kFileStart)) {
                d.says("`{}` has upper-case letters; Forge looks for `{}`", path,
                       lower_ascii(path));
            }
        }
        PackEntry* model = index.find(armature->tree, "models", armature->asset.location);
        if (model == nullptr) {
            if (auto d = sink.diag(RuleId::missing_model, kFileStart)) {
                d.says(
                    "no model `assets/{}/models/{}.json` for this armature: Forge never loads it",
                    printable(armature->asset.location.domain),
                    printable(armature->asset.location.path));
                if (std::string help = suggest_model(index, *armature); !help.empty()) {
                    d->help = help;
                }
            }
            continue;
        }
        if (!facts->syntax_ok) continue;  // Forge never reads this armature's joints
        const ElementCount count = count_elements(index, *model, read);
        switch (count.outcome) {
            case ElementCount::Outcome::known:
                report_counted(*armature, *facts, count, sink);
                break;
            case ElementCount::Outcome::outside:
                if (const auto* first = first_index(*facts)) {
                    DiagnosticBuilder d = sink.diag(RuleId::element_count_unknown, first->span);
                    if (!d) break;
                    // A builtin/ parent is made in code: no folder of files can supply it.
                    const bool builtin =
                        parse_resource_location(count.outside).path.starts_with("builtin/");
                    d.at(first->pointer)
                        .says(
                            "the element indices are not checked: the model's elements come "
                            "from `{}`, {}",
                            shown(count.outside),
                            builtin ? "which the game makes in code (no file holds it)"
                                    : "outside the pack");
                    if (builtin) {
                        d->help =
                            "Nothing to fix here; a `builtin/` model has no file, so `--assets` "
                            "cannot supply it: compare the indices with the elements the mod "
                            "draws";
                    }
                    const PackEntry& last = *count.chain.back();
                    d->related.push_back(related_in(last, last.facts->model().parent_span,
                                                    "the parent outside the pack"));
                }
                break;
            case ElementCount::Outcome::cycle:
                for (auto it = std::find(count.chain.begin(), count.chain.end(), count.stuck);
                     it + 1 < count.chain.end(); ++it) {
                    const PackEntry& looped = **it;
                    if (!cycles_reported.insert(&looped).second || looped.facts == nullptr) {
                        continue;
                    }
                    DiagnosticSink& model_sink = sink_of(looped.id);
                    DiagnosticBuilder d =
                        model_sink.diag(RuleId::parent_cycle, looped.facts->model().parent_span);
                    if (!d) continue;
                    const PackEntry& next = **(it + 1);
                    d.at(parent_pointer())
                        .says("the parents of `{}` lead back to it", model_name(looped));
                    d->related.push_back(
                        related_in(next, next.facts->model().parent_span,
                                   fmt::format("{} names its parent here", model_name(next))));
                }
                break;
            case ElementCount::Outcome::unreadable: {
                const PackEntry& bad = *count.stuck;
                // The model's own finding says it, at its place (a syntax error belongs to
                // the model, not to the armature that needs it).
                if (bad.facts && bad.facts->model().problem_reported && !bad.quiet) break;
                DiagnosticBuilder d = sink.diag(RuleId::unreadable_model, kFileStart);
                if (!d) break;
                const bool own = &bad == model;
                const std::string problem =
                    bad.facts ? bad.facts->model().problem : "cannot be read";
                d.says("the model `{}`{} cannot be used: {}", model_name(bad),
                       own ? "" : " (a parent)", problem);
                if (bad.facts) {
                    d->related.push_back(related_in(bad, bad.facts->model().problem_span,
                                                    "the model cannot be read from here"));
                }
                break;
            }
            case ElementCount::Outcome::no_model:
                break;
        }
    }
}

}  // namespace armlint::pack
