// The RapidJSON reader settings every pass over an armature file uses (the checker and the
// benchmark's bare pass): iterative (no recursion, so no stack overflow on deep input), full
// precision numbers (Forge reads doubles correctly rounded), and Gson's tolerated extras
// (comments, trailing commas, NaN/Infinity) so the checker can report them and read on.
#pragma once

#include <rapidjson/reader.h>

namespace armlint::json {

inline constexpr unsigned kReaderFlags =
    rapidjson::kParseIterativeFlag | rapidjson::kParseFullPrecisionFlag |
    rapidjson::kParseCommentsFlag | rapidjson::kParseTrailingCommasFlag |
    rapidjson::kParseNanAndInfFlag;

}  // namespace armlint::json
