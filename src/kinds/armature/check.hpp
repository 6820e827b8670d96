// One file checked as an armature (an ASM found under armatures/ is checked as an ASM).
#pragma once

#include "armlint/check.hpp"
#include "json/lenient.hpp"

namespace armlint::armature {

FileCheck check(Source& source, const json::LenientReading* lenient, const CheckOptions& options);

}  // namespace armlint::armature
