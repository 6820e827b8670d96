// The rules that need the whole armature: what `joint_clips` refers to, joints nothing animates,
// and whether the file is an armature at all.
#include <fmt/format.h>

#include <algorithm>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "json/pointer.hpp"
#include "kinds/armature/handler.hpp"

namespace armlint::armature {

void Handler::end_document() {
    if (!walker_.root_is_object()) return;
    if (asm_keys_ > 0 && !root_has(Node::joint_map)) {
        // An animation state machine kept under armatures/: its findings as an armature are
        // meaningless, so only the syntax ones stay.
        state_machine_ = true;
        walker_.discard({}, walker_.sink().mark());
        const std::size_t begin = walker_.root_begin();
        if (auto d = walker_.diag(RuleId::asm_file, Span::exact_range(begin, begin + 1)))
            d.says("this is an animation state machine, not an armature; it is not checked");
        return;
    }
    if (root_has(Node::joint_map)) check_references();
    if (root_has(Node::clip_map)) check_unused_joints();
}

// Every joint_clips name must be declared in `joints`.
void Handler::check_references() {
    std::vector<std::string_view> declared;
    for (const auto& [name, key_end] : declared_joints_)
        declared.push_back(name);
    std::sort(declared.begin(), declared.end());
    for (const Reference& ref : references_) {
        if (declared_joints_.contains(ref.joint)) continue;
        std::string pointer = ref.pointer;
        if (pointer.empty()) {
            const Grammar& g = grammar();
            json::append_pointer_token(pointer, g.key_of(id(Node::root), id(Node::clip_map)));
            json::append_pointer_token(pointer, ref.clip);
            json::append_pointer_token(pointer, g.key_of(id(Node::clip), id(Node::joint_clip_map)));
            json::append_pointer_token(pointer, ref.joint);
        }
        DiagnosticBuilder d =
            walker_.diag(RuleId::undeclared_joint, Span::string_token(ref.key_end));
        if (!d) continue;
        d.at(std::move(pointer)).says("joint `{}` is not declared in `joints`", shown(ref.joint));
        if (auto best = closest_name(ref.joint, declared)) {
            d->help = fmt::format("did you mean `{}`?", shown(*best));
        }
        if (auto sole = sole_closest_name(ref.joint, declared)) {
            d->fix = fix::one_edit(
                Applicability::unsafe,
                Edit::replace(Span::string_token(ref.key_end), fix::json_string(*sole)));
        }
    }
}

// Every joint should be animated by some clip.
void Handler::check_unused_joints() {
    for (const auto& [name, key_end] : declared_joints_) {
        if (animated_joints_.contains(name)) continue;
        std::string pointer;
        json::append_pointer_token(pointer, grammar().key_of(id(Node::root), id(Node::joint_map)));
        json::append_pointer_token(pointer, name);
        if (auto d = walker_.diag(RuleId::unused_joint, Span::string_token(key_end)))
            d.at(std::move(pointer)).says("no clip animates joint `{}`", shown(name));
    }
}

}  // namespace armlint::armature
