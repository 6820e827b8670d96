// The benchmark's rows for `armlint sample` and `plot` on long inputs (issue 23): the peak RSS of
// `sample --steps 1000000` (and of --steps 1000, to show it is constant), the time of
// `sample --steps 1000000 | head -2` over that of `--steps 2`, and the size of the SVG of a clip
// of 200,000 samples. `armlint_bench --only sample` runs these alone.
#pragma once

#include <string>

namespace armlint::bench {

// Writes the two inputs into `dir`, measures (best of `runs`), prints the rows and the targets in
// the benchmark's style. Returns how many targets failed (of kStreamTargets).
int run_stream_rows(const std::string& armlint, const std::string& dir, int runs);
inline constexpr int kStreamTargets = 3;

}  // namespace armlint::bench
