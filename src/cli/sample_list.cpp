#include "cli/sample_list.hpp"

#include <set>

#include "armlint/evaluate_state_machine.hpp"
#include "armlint/utf8.hpp"
#include "cli/commands.hpp"

namespace armlint::cli {

int list_armature_names(const Armature& armature, const std::string& kind,
                        const std::string& file) {
    std::string out;
    if (kind == "clips") {
        for (const Clip& clip : armature.clips)
            out += printable(clip.name) + "\n";
    } else if (kind == "joints") {
        std::set<std::string> joints;
        for (const Joint& joint : armature.joints)
            joints.insert(joint.name);
        for (const Clip& clip : armature.clips) {
            for (const JointClip& joint_clip : clip.joint_clips)
                joints.insert(joint_clip.joint);
        }
        for (const std::string& joint : joints)
            out += printable(joint) + "\n";
    } else {
        print_error("--list states: " + file +
                    " is an armature, which has no states (--list clips or --list joints)");
        return kExitUsage;
    }
    write_stdout(out);
    return kExitClean;
}

int list_state_names(const StateMachine& machine, const std::string& kind,
                     const std::string& file) {
    if (kind != "states") {
        print_error("--list " + kind + ": " + file +
                    " is an animation state machine, which plays states (--list states)");
        return kExitUsage;
    }
    std::string out;
    for (const std::string& state : machine.states) {
        if (usable_state(machine, state)) out += printable(state) + "\n";
    }
    write_stdout(out);
    return kExitClean;
}

}  // namespace armlint::cli
