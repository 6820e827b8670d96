// The armature the dry-run commands (sample, plot, preview) work on: the checker builds it,
// and a file Forge would not play (it has errors) or that is a state machine is refused.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "armlint/armature.hpp"
#include "armlint/source.hpp"

namespace armlint::cli {

// The checked armature of `source`; nullopt when refused, with its diagnostics (or why) on
// standard error and `exit_status` set: 1 for errors, 2 for a state machine or a read failure.
// `doing` names the command's work in messages ("sampling"), `refused_as` ends the refusal of a
// file with errors ("it is not sampled"). With `state_machine`, a state machine is not refused:
// *state_machine is set and nullopt returned without a message (`sample` evaluates ASMs).
std::optional<Armature> checked_armature(Source& source, const std::string& name,
                                         std::string_view doing, std::string_view refused_as,
                                         int& exit_status, bool* state_machine = nullptr);

}  // namespace armlint::cli
