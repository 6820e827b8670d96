// The rules on a whole ASM file: states, start state and transitions name states with clips,
// `#clip` and `#parameter` references resolve, no reference loops, and the `identity` name
// (asm-behaviour.md §2 "States, clips, transitions", "References"; §3).
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <set>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "kinds/state_machine/handler.hpp"

namespace armlint::machine {

namespace {

template <typename Items>
std::vector<std::string_view> names_of(const Items& items) {
    std::vector<std::string_view> out;
    for (const auto& item : items)
        out.push_back(item.name);
    return out;
}

bool contains(const std::vector<std::string_view>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The help of a name that names nothing: the close name, else the names there are (`what`:
// "states", "clips", ...), so that the help always says what to write.
void suggest(const DiagnosticBuilder& d, std::string_view written,
             const std::vector<std::string_view>& names, std::string_view what,
             std::string_view otherwise = {}) {
    if (!d) return;
    if (auto best = closest_name(written, names)) {
        d->help = fmt::format("did you mean `{}`?", shown(*best));
        return;
    }
    if (names.empty()) {
        d->help = fmt::format("this file has no {}{}", what, otherwise);
        return;
    }
    constexpr std::size_t kShown = 12;
    std::string list;
    for (std::size_t i = 0; i < names.size() && i < kShown; ++i)
        list += fmt::format("{}`{}`", i == 0 ? "" : ", ", shown(names[i]));
    if (names.size() > kShown) list += fmt::format(" and {} more", names.size() - kShown);
    d->help =
        fmt::format("the {} {} {}{}", what, names.size() == 1 ? "is" : "are", list, otherwise);
}

}  // namespace

void Handler::check_states() {
    const std::vector<std::string_view> clips = names_of(clip_names_);
    const std::vector<std::string_view> states = names_of(state_names_);
    std::set<std::string> usable;
    if (!clips_seen_) return;  // no `clips` (K103/K104 say so): nothing to check against
    for (const Named& state : state_names_) {
        if (contains(clips, state.name)) {
            if (usable.insert(state.name).second) facts_.states.push_back(state.name);
            continue;
        }
        DiagnosticBuilder d = walker_.diag(RuleId::state_without_clip, state.span);
        if (d) {
            d.at(state.pointer).says("state `{}` has no clip of the same name", shown(state.name));
            d->help = fmt::format("add `\"{}\": \"#identity\"` (or its animation) to `clips`",
                                  shown(state.name));
        }
    }
    if (!start_ || !states_seen_) return;
    if (!contains(states, start_->name)) {
        DiagnosticBuilder d = walker_.diag(RuleId::unknown_start_state, start_->span);
        if (d)
            d.at(start_->pointer)
                .says("the start state `{}` is not in `states`", shown(start_->name));
        suggest(d, start_->name, states, "states");
    } else if (!contains(clips, start_->name)) {
        if (auto d = walker_.diag(RuleId::unknown_start_state, start_->span))
            d.at(start_->pointer).says("the start state `{}` has no clip", shown(start_->name));
    }
}

void Handler::check_transitions() {
    const std::vector<std::string_view> states = names_of(state_names_);
    for (const Named& from : from_names_) {
        if (contains(states, from.name)) continue;
        DiagnosticBuilder d = walker_.diag(RuleId::transition_from_unknown_state, from.span);
        if (d)
            d.at(from.pointer)
                .says("`{}` is not a state: its transitions are never used", shown(from.name));
        suggest(d, from.name, states, "states", "; or delete the entry");
    }
    std::vector<std::string_view> usable(facts_.states.begin(), facts_.states.end());
    for (const Reference& target : targets_) {
        facts_.transitions.emplace_back(target.owner, target.name);
        if (contains(usable, target.name)) continue;
        const bool listed = contains(states, target.name);
        DiagnosticBuilder d = walker_.diag(RuleId::transition_to_unknown_state, target.span);
        if (d)
            d.at(target.pointer)
                .says("the transition target `{}` {}", shown(target.name),
                      listed ? "has no clip" : "is not a state");
        if (!listed)
            suggest(d, target.name, states, "states", "; or add it to `states`, with a clip");
    }
}

void Handler::check_clip_references() {
    const std::vector<std::string_view> clips = names_of(clip_names_);
    for (const Reference& ref : clip_refs_) {
        if (ref.name.empty()) {
            if (auto d = walker_.diag(RuleId::undefined_clip, ref.span))
                d.at(ref.pointer).says("a bare `#` names no clip");
            continue;
        }
        if (contains(clips, ref.name)) continue;
        DiagnosticBuilder d = walker_.diag(RuleId::undefined_clip, ref.span);
        if (d) d.at(ref.pointer).says("`#{}` names no clip of this file", shown(ref.name));
        suggest(d, ref.name, clips, "clips", "; or add the clip");
    }
}

void Handler::check_parameter_references() {
    const std::vector<std::string_view> defined = names_of(parameter_names_);
    std::vector<std::string_view> known = defined;
    if (options_.asm_parameters != nullptr) {
        for (const std::string& p : *options_.asm_parameters)
            known.push_back(p);
    }
    std::vector<const Reference*> from_code;
    std::set<std::string> listed;
    for (const Reference& ref : parameter_refs_) {
        if (contains(defined, ref.name)) continue;
        if (options_.asm_parameters_declared) {
            if (contains(known, ref.name)) continue;
            DiagnosticBuilder d = walker_.diag(RuleId::undefined_parameter, ref.span);
            if (d)
                d.at(ref.pointer)
                    .says("`#{}` is defined neither in `parameters` nor in `asm-parameters`",
                          shown(ref.name));
            suggest(d, ref.name, known, "known parameters", "; or add it to `asm-parameters`");
            continue;
        }
        if (listed.insert(ref.name).second) from_code.push_back(&ref);
    }
    if (from_code.empty()) return;
    std::string names, toml;
    for (const Reference* ref : from_code) {
        names += fmt::format("{}`#{}`", names.empty() ? "" : ", ", shown(ref->name));
        toml += fmt::format("{}\"{}\"", toml.empty() ? "" : ", ", shown(ref->name));
    }
    DiagnosticBuilder d = walker_.diag(RuleId::parameter_from_code, from_code.front()->span);
    if (!d) return;
    d.at(from_code.front()->pointer)
        .says("{} {} not defined in `parameters`: the mod's code must supply {}", names,
              from_code.size() == 1 ? "is" : "are", from_code.size() == 1 ? "it" : "them");
    d->help = fmt::format(
        "if the code passes {} to loadASM, declare {} in armlint.toml: asm-parameters = [{}]",
        from_code.size() == 1 ? "it" : "them", from_code.size() == 1 ? "it" : "them", toml);
    for (std::size_t i = 1; i < from_code.size(); ++i) {
        d->related.push_back(Related::at(
            from_code[i]->span, fmt::format("`#{}` is used here", shown(from_code[i]->name))));
    }
}

// A reference whose target leads back to its owner closes a loop: Forge recurses until the
// stack overflows. Each loop is reported once, at the reference that closes it.
void Handler::check_cycles() {
    auto check = [&](const std::vector<Reference>& refs, std::string_view what) {
        std::set<std::string> reported;
        // Does following references from `from` reach `target`?
        std::function<bool(const std::string&, const std::string&, std::set<std::string>&)>
            reaches = [&](const std::string& from, const std::string& target,
                          std::set<std::string>& seen) {
                if (from == target) return true;
                if (!seen.insert(from).second) return false;
                for (const Reference& r : refs) {
                    if (r.owner == from && reaches(r.name, target, seen)) return true;
                }
                return false;
            };
        for (const Reference& ref : refs) {
            if (ref.owner.empty() || reported.contains(ref.owner)) continue;
            std::set<std::string> seen;
            if (!reaches(ref.name, ref.owner, seen)) continue;
            for (const std::string& member : seen)
                reported.insert(member);
            reported.insert(ref.owner);
            DiagnosticBuilder d = walker_.diag(RuleId::reference_cycle, ref.span);
            if (!d) continue;
            d.at(ref.pointer);
            if (ref.name == ref.owner) {
                d.says("the {} `{}` refers to itself", what, shown(ref.owner));
            } else {
                d.says("`#{}` leads back to the {} `{}` that refers to it", shown(ref.name), what,
                       shown(ref.owner));
            }
        }
    };
    check(clip_refs_, "clip");
    check(parameter_refs_, "parameter");
}

void Handler::check_identity_names() {
    auto check = [&](const std::vector<Named>& names, std::string_view what) {
        for (const Named& n : names) {
            if (n.name != "identity") continue;
            if (auto d = walker_.diag(RuleId::unreachable_identity_name, n.span))
                d.at(n.pointer).says(
                    "`#identity` always means the identity {}: this {} can "
                    "never be referenced",
                    what, what);
        }
    };
    check(clip_names_, "clip");
    check(parameter_names_, "parameter");
}

}  // namespace armlint::machine
