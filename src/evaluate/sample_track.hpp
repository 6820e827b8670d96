// Internal to src/evaluate: sampling with the clip time already wrapped, so that a joint clip
// wraps once (wrapping is not idempotent: a tiny negative t wraps to exactly 1.0f).
#pragma once

#include "armlint/evaluate.hpp"

namespace armlint {

EvalResult<float> sample_wrapped_time(const Track& track, bool loop, float wrapped_t);

}  // namespace armlint
