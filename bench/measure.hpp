// The benchmark's passes over the generated files: the bare RapidJSON SAX pass (the checker's
// flags and chunked stream, a no-op handler), armlint's checker in-process, and whole processes
// (fork/exec, wall time, peak RSS from wait4).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace armlint::bench {

double now_seconds();

struct PassResult {
    double seconds = 0;
    std::size_t diagnostics = 0;  // the checker's; always 0 for the bare pass
    std::size_t failures = 0;     // files that could not be opened or were not read as JSON
};

// RapidJSON's reader with kBareReaderFlags over ChunkedStream on a FileSource, no-op handler.
PassResult bare_pass(const std::vector<std::string>& files);
// armlint::check_file with the default CheckOptions on each file as its kind (a file under
// models/ as a block model), as `armlint check` calls it, without the pack rules.
PassResult check_pass(const std::vector<std::string>& files);

struct ProcessResult {
    double seconds = 0;   // wall time from fork to the end of wait4
    long max_rss_kb = 0;  // ru_maxrss of the child
    int exit_code = -1;   // -1 when it did not exit normally
};

// Runs `argv` in `cwd` with standard output (and, when `hide_stderr`, standard error) on
// /dev/null.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& cwd,
                          bool hide_stderr = false);
// Runs `argv` as `argv | head -N` would: standard output a pipe, closed once `lines` lines have
// been read from it, SIGPIPE at its default action (as a shell leaves it).
ProcessResult run_until_lines(const std::vector<std::string>& argv, const std::string& cwd,
                              int lines);
// Runs `body` in a forked child (no exec); its exit code is body's return value.
ProcessResult run_in_child(const std::function<int()>& body);

}  // namespace armlint::bench
