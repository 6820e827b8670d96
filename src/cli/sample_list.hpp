// `armlint sample FILE --list clips|joints|states`: the names a file offers to --clip, --joint
// and --state, one a line (escaped like every printed name), and nothing sampled. The shell
// completion scripts read them to complete those options.
#pragma once

#include <string>

#include "armlint/armature.hpp"
#include "armlint/state_machine.hpp"

namespace armlint::cli {

// The words --list accepts.
inline constexpr const char* kListKinds = "clips|joints|states";

// An armature's clips (file order) or joints (every joint it names, sorted); `states` is a
// usage error. Returns the exit status.
int list_armature_names(const Armature& armature, const std::string& kind, const std::string& file);

// An ASM's states that have a clip (the ones --state accepts), in file order; `clips` and
// `joints` are usage errors. Returns the exit status.
int list_state_names(const StateMachine& machine, const std::string& kind, const std::string& file);

}  // namespace armlint::cli
