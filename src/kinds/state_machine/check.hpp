// One file checked as an animation state machine.
#pragma once

#include <optional>

#include "armlint/check.hpp"
#include "json/lenient.hpp"

namespace armlint::machine {

FileCheck check(Source& source, const json::LenientReading* lenient, const CheckOptions& options);

// The same, for a file that was checked as an armature first and turned out to be an ASM: rule
// S011 says so, as an info, at `first_byte`.
FileCheck check_found_in_armatures(Source& source, const json::LenientReading* lenient,
                                   const CheckOptions& options, Span first_byte);

}  // namespace armlint::machine
