// Printing float32 values so that they read back to the very same float.
#pragma once

#include <string>

namespace armlint {

// The shortest decimal that parses back to `value` (std::to_chars, so "0.1", "1e-07", "100").
// Non-finite values print as Java does: "NaN", "Infinity", "-Infinity". Negative zero prints
// as "-0", keeping the sign bit that Forge's identity shortcuts leave in matrices.
std::string format_float(float value);

// format_float for JSON: finite values are bare numbers, non-finite ones JSON strings
// ("\"NaN\"", "\"Infinity\"", "\"-Infinity\""), because JSON has no literal for them.
std::string format_float_json(float value);

// format_float_json appended to `out` without a temporary (the JSON renderer's hot path).
void append_float_json(std::string& out, float value);

}  // namespace armlint
