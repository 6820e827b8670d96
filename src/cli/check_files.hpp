// Checking the files `armlint check` found, on several threads.
#pragma once

#include <functional>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "armlint/sink.hpp"
#include "pack/discover.hpp"

namespace armlint::cli {

// The policy's rules for one input.
using RulesFor = std::function<FileRules(const Input&)>;

// Reads, checks and locates one input.
FileReport check_input(const Input& input, FileRules rules);

// Checks every input on `jobs` threads (0: one per core). The reports come back in input
// order whatever the threads' timing, so the output is the same as with one job.
std::vector<FileReport> check_in_parallel(const std::vector<Input>& inputs, unsigned jobs,
                                          const RulesFor& rules_for);

}  // namespace armlint::cli
