#include "cli/sample_state_machine.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "armlint/java_numbers.hpp"
#include "armlint/state_sample_report.hpp"
#include "armlint/utf8.hpp"
#include "cli/commands.hpp"
#include "cli/load_state_machine.hpp"
#include "cli/render_io.hpp"
#include "cli/sample_list.hpp"
#include "cli/terminal.hpp"
#include "pack/input_path.hpp"
#include "pack/model_armatures.hpp"
#include "pack/resource_location.hpp"

namespace armlint::cli {

namespace {

// --param name=value, as the constants the mod's code would pass to loadASM.
bool parse_params(const std::vector<std::string>& params, CustomParameters& custom) {
    for (const std::string& param : params) {
        const auto equals = param.find('=');
        std::optional<float> value;
        if (equals != std::string::npos && equals > 0) {
            value = java_parse_float(param.substr(equals + 1));
        }
        if (!value) {
            print_error("--param: `" + printable(param) + "` is not NAME=NUMBER");
            return false;
        }
        custom[param.substr(0, equals)] = *value;
    }
    return true;
}

// Every --param names a parameter the ASM reads from the mod's code (a usage error otherwise:
// Forge would never look it up).
bool params_used(const StateMachine& machine, const CustomParameters& custom,
                 const std::string& file) {
    const std::vector<std::string> used = code_parameters(machine);
    for (const auto& [name, value] : custom) {
        if (std::find(used.begin(), used.end(), name) != used.end()) continue;
        const std::string why =
            machine.parameter(name) != nullptr
                ? "defines `" + printable(name) +
                      "` in its `parameters`, which win over the mod's (Forge never reads this "
                      "value)"
                : "reads no parameter `" + printable(name) + "` from the mod's code";
        print_error("--param " + printable(name) + ": " + file + " " + why +
                    "; the ones it reads from the mod's code are: " + name_list(used));
        return false;
    }
    return true;
}

// The parameters the state's tree reads from the mod's code are all given: Forge reads each
// when it plays the state (the pose and the events of every frame), and throws "Couldn't
// resolve parameter value" for one it lacks.
bool params_given(const StateMachine& machine, const CustomParameters& custom,
                  const std::string& state) {
    std::vector<std::string> needed;
    add_code_parameters(*machine.clip(state), machine, needed);
    std::vector<std::string> missing;
    for (const std::string& name : needed) {
        if (!custom.contains(name)) missing.push_back(name);
    }
    if (missing.empty()) return true;
    std::string options;
    for (const std::string& name : missing)
        options += (options.empty() ? "" : " ") + ("--param " + printable(name) + "=VALUE");
    const bool one = missing.size() == 1;
    std::string message = "state `" + printable(state) + "` needs " +
                          (one ? "the parameter " : "the parameters ") + name_list(missing) +
                          ", which the mod's code supplies: give " + options +
                          " (Forge throws \"Couldn't resolve parameter value\" without " +
                          (one ? "it" : "them") + ")";
    if (needed.size() != missing.size()) message += "; its tree reads " + name_list(needed);
    print_error(message);
    return false;
}

std::string usable_states(const StateMachine& machine) {
    std::vector<std::string> usable;
    for (const std::string& state : machine.states) {
        if (usable_state(machine, state)) usable.push_back(state);
    }
    return name_list(usable);
}

bool choose_state(const StateMachine& machine, const StateSampleSettings& s, std::string& state,
                  const std::string& name) {
    state = s.state.empty() ? machine.start_state : s.state;
    if (usable_state(machine, state)) return true;
    print_error("no state `" + printable(state) + "` with a clip in " + name +
                "; its states are: " + usable_states(machine));
    return false;
}

// --joint names a joint of the armature the state plays (as for `sample ARMATURE`).
bool joints_exist(const Armature& armature, const std::vector<std::string>& wanted,
                  const std::string& file) {
    auto known = [&armature](const std::string& joint) {
        for (const Joint& j : armature.joints) {
            if (j.name == joint) return true;
        }
        for (const Clip& clip : armature.clips) {
            for (const JointClip& jc : clip.joint_clips) {
                if (jc.joint == joint) return true;
            }
        }
        return false;
    };
    for (const std::string& joint : wanted) {
        if (known(joint)) continue;
        std::vector<std::string> names;
        for (const Joint& j : armature.joints)
            names.push_back(j.name);
        print_error("no joint `" + printable(joint) + "` in " + file +
                    ", the armature the state plays; its joints are: " + name_list(names));
        return false;
    }
    return true;
}

void print_notes(const StateSampleReport& report, const pack::ModelArmatures& armatures) {
    if (!report.model_missing) return;
    // The reference is `<location>@<clip>` (state_sample_report.cpp writes it so).
    const auto reference = pack::split_model_clip(report.reference);
    if (!reference) return;
    std::fprintf(stderr, "note: %s\n",
                 armatures.missing_note(reference->location, reference->clip).c_str());
}

}  // namespace

int run_sample_state_machine(Source& source, const StateSampleSettings& s) {
    int status = kExitClean;
    const std::optional<StateMachine> machine = load_state_machine(source, s.name, status);
    if (!machine) return status;
    if (!s.list.empty()) return list_state_names(*machine, s.list, s.name);
    CustomParameters custom;
    StateSampleRequest request;
    if (!parse_params(s.params, custom) || !params_used(*machine, custom, s.name) ||
        !choose_state(*machine, s, request.state, s.name) ||
        !params_given(*machine, custom, request.state)) {
        return kExitUsage;
    }
    request.times = s.request.times;
    request.poll_windows = s.request.poll_windows;
    request.armature = s.request;
    // The ASM's real place says where its pack is, whatever the working folder.
    std::optional<std::string> pack_root = pack::pack_root_of(real_input_path(s.path));
    if (pack_root) pack_root = shown_from_working_folder(*pack_root);
    pack::ModelArmatures armatures(pack_root, kMaxPictureInput);
    MachineContext context{*machine, custom, [&armatures](const std::string& location) {
                               return armatures.find(location);
                           }};
    StateSampleReport report = sample_state(context, s.name, request);
    report.table_width = terminal_width(STDOUT_FILENO);
    if (report.armature) {
        const std::string location = pack::split_model_clip(report.reference)->location;
        report.armature->file = printable(armatures.armature_file(location));
        report.armature->table_width = report.table_width;
        if (!joints_exist(*armatures.find(location), s.request.joints, report.armature->file)) {
            return kExitUsage;
        }
    }
    if (report.blend) {
        // --joint names a joint that either side of the blend animates.
        const std::vector<std::string> joints =
            clip_tree_joints(*machine->clip(request.state), context);
        for (const std::string& joint : s.request.joints) {
            if (std::find(joints.begin(), joints.end(), joint) != joints.end()) continue;
            print_error("no joint `" + printable(joint) + "` in the clips state `" +
                        printable(request.state) +
                        "` blends; its joints are: " + name_list(joints));
            return kExitUsage;
        }
    }
    write_stdout(render_state_sample(report, s.format));
    print_notes(report, armatures);
    std::vector<std::string> errors, not_evaluated;
    collect_state_errors(report, errors, not_evaluated);
    for (const std::string& m : not_evaluated)
        std::fprintf(stderr, "note: %s\n", printable(m).c_str());
    for (const std::string& m : errors)
        print_error(m);
    return errors.empty() ? kExitClean : kExitErrors;
}

}  // namespace armlint::cli
