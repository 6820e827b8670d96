// The language server's re-check latency: after a one-character change in a 1,000-line armature
// (with its model and an ASM that names it), the time until `armlint lsp` publishes the new
// version's diagnostics, against `armlint check FILE` of the same file as a process.
#pragma once

#include <string>

namespace armlint::bench {

// Prints its rows and its target line; returns whether the target (<= 0.5x) held.
bool measure_lsp_recheck(const std::string& dir, const std::string& armlint, int runs);

}  // namespace armlint::bench
