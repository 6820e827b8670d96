// One file checked as a block model: only what makes Minecraft refuse it is the model's own
// finding; the rest of what the pack needs of it is its facts (elements, parent).
#pragma once

#include "armlint/check.hpp"
#include "json/lenient.hpp"

namespace armlint::model {

FileCheck check(Source& source, const json::LenientReading* lenient, const CheckOptions& options);

}  // namespace armlint::model
