// `armlint lsp`: the language server, on standard input and output. Each check is what
// `armlint check FILE` would do (the nearest armlint.toml, its severity, the file's pack and
// dependents), with the editor's open buffers read instead of the disk.
#include <csignal>
#include <filesystem>

#include "armlint/version.hpp"
#include "cli/check_settings.hpp"
#include "cli/commands.hpp"
#include "cli/explanation.hpp"
#include "lsp/server.hpp"

namespace armlint::cli {

namespace {

// Why the configuration a check with these settings reads cannot be used; empty when it can.
std::string configuration_problem(const CheckSettings& settings) {
    const ConfigSearch search = find_config(config_start(settings.paths, settings.stdin_filename));
    if (!search.error.empty()) return search.error;
    if (!search.path) return {};
    Config config;
    std::vector<ConfigError> errors;
    if (load_config(*search.path, config, errors)) return {};
    std::string problem;
    for (const ConfigError& e : errors)
        problem += e.format() + "\n";
    return problem;
}

lsp::EditorCheck check_for_editor(const lsp::CheckRequest& request) {
    CheckSettings settings;
    settings.paths = {request.path};
    // A buffer not saved yet has no file: it is checked as `--stdin-filename PATH -` checks it,
    // as the file at its path would be, in that folder's pack.
    const std::shared_ptr<const std::string> unsaved =
        std::filesystem::exists(request.path) || !request.overlays ||
                !request.overlays->count(request.path)
            ? nullptr
            : request.overlays->at(request.path);
    if (unsaved) {
        settings.paths = {"-"};
        settings.stdin_filename = request.path;
    }
    // A broken configuration is said (window/showMessage) and the buffer still checked, with
    // the defaults, rather than not at all.
    lsp::EditorCheck check;
    check.configuration_problem = configuration_problem(settings);
    settings.no_config = !check.configuration_problem.empty();
    RunSettings run;
    if (!resolve(settings, run)) {
        settings.no_config = true;
        run = RunSettings{};
        resolve(settings, run);
    }
    RunOptions options = run_options(settings, run, unsaved.get());
    options.overlays = request.overlays;
    options.fix = request.fix;
    check.result = run_check(options);
    return check;
}

}  // namespace

Runner add_lsp_command(Parser& parser) {
    parser.add_command("lsp",
                       "Run the language server (LSP 3.17 on standard input and output): "
                       "diagnostics as you type, fixes, hover");
    return [](const CommandLine&) {
        // A client that goes away ends the writes, not the process mid-message.
        std::signal(SIGPIPE, SIG_IGN);
        lsp::Hooks hooks;
        hooks.check = check_for_editor;
        hooks.explain = [](RuleId rule) { return explanation(rule_info(rule)); };
        hooks.version = std::string(kVersion);
        return lsp::serve(0, 1, hooks);
    };
}

}  // namespace armlint::cli
