// Runs the real armlint binary for end-to-end tests.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace armlint::testing {

// Every child is killed (SIGALRM, set before exec) when it runs this long: a hang fails its test
// instead of stopping the run, and "it ends" is asserted without timing anything. Generous, so that
// no run on a loaded machine comes near it (ten times more under the sanitizers).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr unsigned kHangGuardSeconds = 1200;
#else
inline constexpr unsigned kHangGuardSeconds = 120;
#endif

struct ProcessResult {
    int exit_code = -1;  // -1 when killed by a signal
    int signal = 0;
    bool hung = false;     // killed by the hang guard (kHangGuardSeconds)
    std::string out;       // standard output
    std::string err;       // standard error
    long max_rss_kib = 0;  // peak resident memory of the child
};

// Runs ARMLINT_BINARY with `args` in `cwd` (default: the project root), feeding `input` on
// standard input. `env` entries NAME=VALUE are set in the child's environment; a bare NAME is
// removed from it.
ProcessResult run_armlint(const std::vector<std::string>& args, const std::string& input = "",
                          const std::vector<std::string>& env = {}, const std::string& cwd = "");

// The next piece of standard input to write; empty when there is no more.
using InputPieces = std::function<std::string_view()>;

// Runs `argv` (argv[0] is the program's path) like run_armlint runs armlint, writing standard
// input piece by piece, so that a test can feed more than it holds; a child that stops
// reading ends the input.
ProcessResult run_process(const std::vector<std::string>& argv, const InputPieces& input,
                          const std::vector<std::string>& env = {}, const std::string& cwd = "");

}  // namespace armlint::testing
