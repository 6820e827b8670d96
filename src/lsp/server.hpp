// `armlint lsp`: a Language Server Protocol 3.17 server on two file descriptors. The library
// part knows the protocol, the documents and the checks' results; how a file is checked (its
// configuration, the rules' texts) comes from the command layer through Hooks, so that nothing
// here reads configuration files or the environment.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "armlint/rules.hpp"
#include "core/source_manager.hpp"
#include "pack/pipeline.hpp"

namespace armlint::lsp {

// One `armlint check` of the file at `path` (absolute), with the open buffers as overlays; with
// `fix`, as `--diff` would run it (each report's fixed_text), changing nothing. A file that is
// only a buffer (not saved yet) is reported as standard input.
struct CheckRequest {
    std::string path;
    std::shared_ptr<const Overlays> overlays;
    bool fix = false;
};

// A check's result, and why the file's configuration could not be used (the check then ran
// with the defaults); empty when it could.
struct EditorCheck {
    RunResult result;
    std::string configuration_problem;
};

struct Hooks {
    // Called from two threads at once (diagnostics, and code actions): must be thread-safe.
    std::function<EditorCheck(const CheckRequest&)> check;
    std::function<std::string(RuleId)> explain;  // `armlint explain`'s text of a rule
    std::string version;                         // serverInfo.version
};

// Serves until `exit` (or the end of the input); returns the exit status the protocol asks for:
// 0 after a shutdown request, 1 otherwise.
int serve(int in_fd, int out_fd, const Hooks& hooks);

}  // namespace armlint::lsp
