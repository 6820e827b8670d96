// The RapidJSON reader settings every pass over a JSON file of a pack uses: iterative (no
// recursion, so no stack overflow on deep input), Gson's tolerated extras (comments, trailing
// commas, NaN/Infinity) so the checker can report them and read on, and every number handed
// over as its text: armlint converts it as Gson does (gson_number_value, correctly rounded by
// std::from_chars), and a message can quote it as written, however long. (RapidJSON 1.1.0's own
// full-precision conversion reads `0e-45` as 1.8e-12, through __builtin_clzll(0).)
#pragma once

#include <rapidjson/reader.h>

namespace armlint::json {

inline constexpr unsigned kReaderFlags =
    rapidjson::kParseIterativeFlag | rapidjson::kParseNumbersAsStringsFlag |
    rapidjson::kParseCommentsFlag | rapidjson::kParseTrailingCommasFlag |
    rapidjson::kParseNanAndInfFlag;

// The benchmark's floor, a bare pass: the same settings, but RapidJSON converts the numbers
// itself (full precision), as any reader of the file has to.
inline constexpr unsigned kBareReaderFlags =
    (kReaderFlags & ~rapidjson::kParseNumbersAsStringsFlag) | rapidjson::kParseFullPrecisionFlag;

}  // namespace armlint::json
