// What a check site needs to attach a fix to its diagnostic: the replacement texts written the
// way Forge reads them back. The edits themselves are plain data (diagnostic.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "armlint/diagnostic.hpp"
#include "report/escape.hpp"

namespace armlint::fix {

// A fix of one edit.
Fix one_edit(Applicability applicability, Edit edit);

// `text` as a JSON string literal, quotes included: the one JSON string escaper
// (report/escape.hpp), named here too because check sites spell it `fix::json_string`.
using armlint::json_string;

// A JSON number literal that Gson reads as `value` where a float is expected: `written` itself
// (trimmed) when it already is one, else the shortest form of the double. None for NaN and the
// infinities, which JSON cannot write.
std::optional<std::string> json_number_literal(std::string_view written, double value);

// `value` in plain decimal notation (no exponent, no sign for 0), the shortest text that
// Float.parseFloat reads back as the same float.
std::string plain_decimal(float value);

}  // namespace armlint::fix
