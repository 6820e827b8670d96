// fuzz_sample's input: a first line that says what to sample, then the armature file.
//   TIME[,TIME...][;FROM:TO[,FROM:TO...][;FLAGS]]
// Times are read as `--at` reads them (Java's Float.parseFloat), windows as `--poll`; FLAGS
// holds `m` (with matrices), `e` (with elements) and `c` (only the first clip). Pieces that do
// not parse are skipped; at most kMaxTimes times and kMaxWindows windows are taken.
#pragma once

#include <string_view>

#include "armlint/sample_report.hpp"

namespace armlint::fuzz {

inline constexpr std::size_t kMaxTimes = 16;
inline constexpr std::size_t kMaxWindows = 16;

struct SampleInput {
    SampleRequest request;
    std::string_view file;
    bool first_clip_only = false;
};

SampleInput split_sample_input(std::string_view bytes);

}  // namespace armlint::fuzz
