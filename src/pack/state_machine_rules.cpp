#include "pack/state_machine_rules.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"

namespace armlint::pack {

namespace {

std::string written(const StateMachineFacts::ModelClip& ref) {
    return printable(ref.location + "@" + ref.clip);
}

// What a suggested `<namespace>:<path>@<clip>` would find: a suggestion is offered as it
// is only when Forge would play the clip through it.
enum class Reach { plays, unreachable_namespace, no_model, no_clip };

Reach reach_of(PackIndex& index, const FactsOf& read, const std::string& tree,
               const ResourceLocation& loc, const std::string& clip) {
    // 1.12.2 keeps a namespace only from two letters: no text names a one-letter one.
    if (parse_resource_location(loc.domain + ":" + loc.path).domain != loc.domain) {
        return Reach::unreachable_namespace;
    }
    if (index.find(tree, "models", loc) == nullptr) return Reach::no_model;
    PackEntry* armature = index.find(tree, "armatures", loc);
    const FileFacts* facts = armature != nullptr ? read(*armature) : nullptr;
    if (facts != nullptr && facts->syntax_ok && facts->kind == FileKind::armature) {
        const auto& clips = facts->armature().clips;
        if (std::none_of(clips.begin(), clips.end(),
                         [&](const ArmatureFacts::Clip& c) { return c.name == clip; })) {
            return Reach::no_clip;
        }
    }
    return Reach::plays;
}

// The help for the location the modder probably meant, `loc` (an armature that exists), once
// checked against the pack: "did you mean" when it plays, else what it still lacks.
std::string offer(PackIndex& index, const FactsOf& read, const std::string& tree,
                  const ResourceLocation& loc, const std::string& clip,
                  const std::string& mistakes) {
    const std::string meant =
        fmt::format("{}:{}@{}", printable(loc.domain), printable(loc.path), printable(clip));
    switch (reach_of(index, read, tree, loc, clip)) {
        case Reach::plays:
            return fmt::format("did you mean `{}`{}?", meant, mistakes);
        case Reach::unreachable_namespace:
            return fmt::format(
                "the armature is `assets/{}/armatures/{}.json`, but no location can name it: "
                "Forge reads a one-letter namespace such as `{}:` as `minecraft:`; rename the "
                "namespace folder to two letters or more",
                printable(loc.domain), printable(loc.path), printable(loc.domain));
        case Reach::no_model:
            return fmt::format(
                "`{}`{} names the armature `assets/{}/armatures/{}.json`, but it still finds no "
                "clip: there is no model `assets/{}/models/{}.json` either (Forge reads "
                "armatures through their model); add the model and write `{}`",
                meant, mistakes, printable(loc.domain), printable(loc.path), printable(loc.domain),
                printable(loc.path), meant);
        case Reach::no_clip:
            return fmt::format(
                "`{}:{}`{} is the armature meant, but it has no clip `{}`: add the clip or "
                "name one it has",
                printable(loc.domain), printable(loc.path), mistakes, printable(clip));
    }
    return {};
}

// The location the modder probably meant, when the written one misses by a known mistake: a
// leading '/', a `.json` suffix, upper-case letters in the file name, a one-letter or wrong
// namespace. Every suggestion is checked against the pack (offer). Empty when none fits.
std::string near_miss(PackIndex& index, const FactsOf& read, const std::string& tree,
                      const ResourceLocation& loc, const std::string& written_location,
                      const std::string& own_domain, const std::string& clip) {
    std::string path = loc.path;
    std::string mistakes;
    if (path.starts_with('/')) mistakes += " without the leading `/`";
    while (path.starts_with('/'))
        path.erase(0, 1);
    if (path.ends_with(".json")) {
        path.resize(path.size() - 5);
        mistakes += mistakes.empty() ? " without `.json`" : " and `.json`";
    }
    auto suggestion = [&](const std::string& domain, const std::string& p) {
        return offer(index, read, tree, {domain, p}, clip, mistakes);
    };
    if (path != loc.path && index.find(tree, "armatures", {loc.domain, path}) != nullptr) {
        return suggestion(loc.domain, path);
    }
    for (const PackEntry* a : index.in_folder(tree, "armatures", loc.domain)) {
        if (lower_ascii(a->asset.location.path) == path) {
            return fmt::format(
                "the armature is `armatures/{}.json`, but Forge looks up `{}:{}` in lower case "
                "and never finds it: rename the files (armature and model) to lower case{}",
                printable(a->asset.location.path), printable(loc.domain), printable(path),
                mistakes.empty() ? std::string()
                                 : ", and write `" + printable(loc.domain) + ":" + printable(path) +
                                       "@" + printable(clip) + "`" + mistakes);
        }
    }
    // A namespace of one letter is none (1.12.2 keeps the text before ':' only from index 2):
    // `x:block/y` is `minecraft:block/y`. The file may be in the state machine's own namespace.
    if (written_location.find(':') == 1) {
        mistakes += " (`" + written_location.substr(0, 2) +
                    "` is one letter, which Forge reads as the `minecraft` namespace)";
    }
    if (own_domain != loc.domain && index.find(tree, "armatures", {own_domain, path}) != nullptr) {
        return suggestion(own_domain, path);
    }
    for (const PackEntry* a : index.entries_of(FileKind::armature)) {
        if (a->tree == tree && a->asset.location.path == path &&
            a->asset.location.domain != loc.domain) {
            return suggestion(a->asset.location.domain, path);
        }
    }
    return {};
}

class StateMachineRules {
  public:
    StateMachineRules(PackIndex& index, const FactsOf& read, const SinkOf& sink_of)
        : index_(index), read_(read), sink_of_(sink_of) {}

    void check(const PackEntry& machine) {
        const StateMachineFacts& facts = machine.facts->state_machine();
        for (const StateMachineFacts::ModelClip& ref : facts.model_clips)
            check_reference(machine, facts, ref);
        check_trigger_events(machine, facts);
    }

  private:
    // The machine's sink's decision on a diagnostic of `rule` at `span`: what is kept is filled
    // in, at `pointer`.
    DiagnosticBuilder diag(const PackEntry& machine, RuleId rule, Span span,
                           const std::string& pointer) {
        DiagnosticBuilder d = sink_of_(machine.id).diag(rule, span);
        if (d) d.at(pointer);
        return d;
    }
    DiagnosticBuilder diag(const PackEntry& machine, RuleId rule,
                           const StateMachineFacts::ModelClip& ref) {
        return diag(machine, rule, ref.span, ref.pointer);
    }

    void not_found(const PackEntry& machine, const StateMachineFacts::ModelClip& ref,
                   std::string_view why, std::string_view help) {
        if (auto d = diag(machine, RuleId::model_clip_not_found, ref)) {
            d.says("`{}` finds no clip: {}", written(ref), why);
            if (!help.empty()) d->help = help;
        }
    }

    void check_reference(const PackEntry& machine, const StateMachineFacts& facts,
                         const StateMachineFacts::ModelClip& ref) {
        if (ref.location.find('#') != std::string::npos) {
            not_found(machine, ref,
                      "a location with `#` names a blockstate variant, and those have no clips",
                      "name the block model itself, `<namespace>:block/<name>@<clip>`");
            return;
        }
        const ResourceLocation loc = parse_resource_location(ref.location);
        if (loc.path.rfind("builtin/", 0) == 0) {
            not_found(machine, ref, "a `builtin/` model has no clips", {});
            return;
        }
        // Forge's B3D loader takes `.b3d` paths (in namespaces a mod registered): such a model
        // has one clip, `main`. OBJ models have none.
        if (loc.path.ends_with(".b3d")) {
            if (ref.clip != "main") {
                if (auto d = diag(machine, RuleId::model_clip_not_found, ref)) {
                    d.says("`{}` finds no clip: a B3D model's only clip is `main`", written(ref));
                    d->help = fmt::format("write `{}@main`", printable(ref.location));
                }
            }
            return;
        }
        if (loc.path.ends_with(".obj")) {
            not_found(machine, ref, "an OBJ model has no clips", {});
            return;
        }
        const std::string shown_armature =
            fmt::format("assets/{}/armatures/{}.json", printable(loc.domain), printable(loc.path));
        // A path with an empty folder name (a leading '/', "//") names no file in a jar or a
        // resource pack, even where a file system would collapse the slashes.
        const bool empty_folder =
            loc.path.starts_with('/') || loc.path.find("//") != std::string::npos;
        PackEntry* armature = empty_folder ? nullptr : index_.find(machine.tree, "armatures", loc);
        if (armature == nullptr) {
            if (auto d = diag(machine, RuleId::model_clip_not_found, ref)) {
                d.says("`{}` finds no clip: there is no armature `{}`", written(ref),
                       shown_armature);
                std::string help = near_miss(index_, read_, machine.tree, loc, ref.location,
                                             machine.asset.location.domain, ref.clip);
                if (!help.empty()) d->help = std::move(help);
            }
            return;
        }
        if (index_.find(machine.tree, "models", loc) == nullptr) {
            DiagnosticBuilder d = diag(machine, RuleId::model_clip_not_found, ref);
            if (!d) return;
            const std::string model =
                fmt::format("assets/{}/models/{}.json", printable(loc.domain), printable(loc.path));
            d.says("`{}` finds no clip: there is no model `{}`, so Forge never reads the armature",
                   written(ref), model);
            d->help =
                "add the block model of the same name (Forge reads armatures through their model)";
            d->related.push_back(Related::missing_file(display_of(machine.tree + model),
                                                       "the model Forge looks for"));
            d->cause = fmt::format("{}:{}, which has no model", printable(loc.domain),
                                   printable(loc.path));
            return;
        }
        const FileFacts* read = read_(*armature);
        if (read == nullptr || !read->syntax_ok || read->kind != FileKind::armature) {
            if (auto d = diag(machine, RuleId::model_clip_not_found, ref)) {
                d.says("`{}` finds no clip: the armature `{}` cannot be read", written(ref),
                       shown_armature);
                d->related.push_back(
                    related_in(*armature, Span::exact_range(0, 1), "the armature"));
            }
            return;
        }
        const ArmatureFacts& a = read->armature();
        if (!a.has_clips) {
            if (auto d = diag(machine, RuleId::armature_without_clips, ref)) {
                d.says("the armature `{}` has no `clips`", shown_armature);
                d->related.push_back(
                    related_in(*armature, Span::exact_range(0, 1), "the armature"));
            }
            return;
        }
        const auto clip =
            std::find_if(a.clips.begin(), a.clips.end(),
                         [&](const ArmatureFacts::Clip& c) { return c.name == ref.clip; });
        if (clip == a.clips.end()) {
            DiagnosticBuilder d = diag(machine, RuleId::model_clip_not_found, ref);
            if (!d) return;
            d.says("the armature `{}` has no clip `{}`", shown_armature, printable(ref.clip));
            std::vector<std::string_view> names;
            for (const ArmatureFacts::Clip& c : a.clips)
                names.push_back(c.name);
            d->help = did_you_mean(ref.clip, names, "its clips are ");
            // The armature's clips (its first one), rather than the file's first byte.
            d->related.push_back(
                a.clips.empty() ? related_in(*armature, Span::exact_range(0, 1), "the armature")
                                : related_in(*armature, a.clips.front().span,
                                             "the armature's clips start here"));
            d->cause = fmt::format("{}:{}, whose armature lacks the clip", printable(loc.domain),
                                   printable(loc.path));
            return;
        }
        check_transition_events(machine, facts, ref, *armature, *clip);
    }

    // Each `!transition:NAME` of the clip, for each state that can fire it.
    void check_transition_events(const PackEntry& machine, const StateMachineFacts& facts,
                                 const StateMachineFacts::ModelClip& ref, const PackEntry& armature,
                                 const ArmatureFacts::Clip& clip) {
        for (const ArmatureFacts::Event& event : clip.events) {
            const EventSource source{event.text,
                                     ref.span,
                                     ref.pointer,
                                     ref.states,
                                     ref.code_parameters,
                                     fmt::format("plays `{}`, whose event", written(ref)),
                                     ""};
            check_event(machine, facts, source, [&](Diagnostic& d) {
                d.related.push_back(related_in(armature, event.span, "the event"));
            });
        }
    }

    // The `!transition:NAME` event of each trigger_positive, for each state that can fire it.
    void check_trigger_events(const PackEntry& machine, const StateMachineFacts& facts) {
        for (const StateMachineFacts::TriggerEvent& e : facts.trigger_events) {
            const EventSource source{e.text,
                                     e.span,
                                     e.pointer,
                                     e.states,
                                     e.code_parameters,
                                     "fires the trigger_positive event",
                                     ", which"};
            check_event(machine, facts, source, [](Diagnostic&) {});
        }
    }

    struct EventSource {
        const std::string& text;
        Span span;
        const std::string& pointer;
        const std::vector<std::string>& states;
        const std::vector<std::string>& code_parameters;
        std::string how;     // "plays `x@y`, whose event", "fires the trigger_positive event"
        std::string joiner;  // between the event and what it needs: "", ", which"
    };

    template <typename Decorate>
    void check_event(const PackEntry& machine, const StateMachineFacts& facts,
                     const EventSource& source, Decorate decorate) {
        constexpr std::string_view kPrefix = "!transition:";
        if (!source.text.starts_with(kPrefix)) return;
        const std::string target = source.text.substr(kPrefix.size());
        const bool usable =
            std::find(facts.states.begin(), facts.states.end(), target) != facts.states.end();
        for (const std::string& state : source.states) {
            const bool edge = std::find(facts.transitions.begin(), facts.transitions.end(),
                                        std::pair(state, target)) != facts.transitions.end();
            if (usable && edge) continue;
            DiagnosticBuilder d =
                diag(machine, RuleId::transition_event_target, source.span, source.pointer);
            if (!d) continue;
            const std::string what = fmt::format("state `{}` {} `{}`", printable(state), source.how,
                                                 printable(source.text));
            if (usable) {
                d.says("{}{} needs a transition from `{}` to `{}`", what, source.joiner,
                       printable(state), printable(target));
            } else {
                d.says("{}{} names no state with a clip", what, source.joiner);
            }
            d->help = usable ? fmt::format("add `\"{}\"` to the transitions of `{}`",
                                           printable(target), printable(state))
                             : std::string(rule_info(RuleId::transition_event_target).fix);
            if (!source.code_parameters.empty()) {
                std::string names;
                const std::size_t n = source.code_parameters.size();
                for (std::size_t i = 0; i < n; ++i) {
                    names += fmt::format("{}`#{}`",
                                         i == 0       ? ""
                                         : i + 1 == n ? " and "
                                                      : ", ",
                                         printable(source.code_parameters[i]));
                }
                d->note = fmt::format(
                    "{} When it fires depends on {}, which the mod's code supplies: armlint "
                    "cannot tell whether it does in play, only that Forge throws when it does.",
                    rule_info(RuleId::transition_event_target).forge, names);
            }
            decorate(*d);
        }
    }

    PackIndex& index_;
    const FactsOf& read_;
    const SinkOf& sink_of_;
};

}  // namespace

void check_state_machines(PackIndex& index, const FactsOf& read, const SinkOf& sink_of) {
    StateMachineRules rules(index, read, sink_of);
    for (FileKind kind : {FileKind::armature, FileKind::state_machine}) {
        for (PackEntry* e : index.entries_of(kind)) {
            if (e->facts != nullptr && !e->quiet && e->facts->kind == FileKind::state_machine) {
                rules.check(*e);
            }
        }
    }
}

}  // namespace armlint::pack
