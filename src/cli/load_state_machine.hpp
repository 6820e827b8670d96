// The state machine `armlint sample ASM` evaluates: the checker builds it (CheckOptions
// .build_state_machine), and a file Forge would not load (it has errors) is refused.
#pragma once

#include <optional>
#include <string>

#include "armlint/source.hpp"
#include "armlint/state_machine.hpp"

namespace armlint::cli {

// The StateMachine of `source`; nullopt when refused, with why on standard error and
// `exit_status` set (1: the file has errors or no machine was built).
std::optional<StateMachine> load_state_machine(Source& source, const std::string& name,
                                               int& exit_status);

}  // namespace armlint::cli
