// The RapidJSON reader settings every pass over a JSON file of a pack uses: iterative (no
// recursion, so no stack overflow on deep input), and Gson's tolerated extras (comments, trailing
// commas, NaN/Infinity) so the checker can report them and read on. RapidJSON converts the
// numbers itself, at its normal precision: the walker keeps that value where it is provably
// Gson's and converts the literal's bytes again where it may not be (json/walker.hpp).
#pragma once

#include <rapidjson/reader.h>

namespace armlint::json {

inline constexpr unsigned kReaderFlags =
    rapidjson::kParseIterativeFlag | rapidjson::kParseCommentsFlag |
    rapidjson::kParseTrailingCommasFlag | rapidjson::kParseNanAndInfFlag;

// The same, with every number handed over as its text, for the lenient reading's small probes
// (json/lenient.cpp), which judge a token by what RapidJSON makes of its text.
inline constexpr unsigned kTextNumberReaderFlags =
    kReaderFlags | rapidjson::kParseNumbersAsStringsFlag;

// The benchmark's floor, a bare pass: iterative, nothing else (bench/measure.cpp).
inline constexpr unsigned kBareReaderFlags = rapidjson::kParseIterativeFlag;

}  // namespace armlint::json
