// Merging armlint.toml and the command line into the settings of one `armlint check` run. The
// command line wins: --select and --ignore replace the file's lists, the rest override.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "cli/check_settings.hpp"
#include "cli/commands.hpp"

namespace armlint::cli {

namespace {

bool read_config(const CheckSettings& settings, RunSettings& run) {
    if (settings.no_config) {
        run.config_note = "none (--no-config)";
        return true;
    }
    std::string path = settings.config_path;
    if (path.empty()) {
        const ConfigSearch search = find_config(config_start(run.paths, settings.stdin_filename));
        if (!search.error.empty()) return print_error(search.error), false;
        if (!search.path) {
            run.config_note = fmt::format(
                "none (no armlint.toml or .armlint.toml in {} or above it, up to the "
                "repository root)",
                display_path(search.start));
            return true;
        }
        path = *search.path;
    } else if (!std::filesystem::is_regular_file(path)) {
        std::error_code ec;
        const bool folder = std::filesystem::is_directory(path, ec);
        return print_error("cannot read the configuration " + display_path(path) +
                           (folder ? ": it is a folder, not a file" : "")),
               false;
    }
    run.config_note = display_path(path);
    std::vector<ConfigError> errors;
    if (load_config(path, run.config, errors)) return true;
    for (const ConfigError& e : errors)
        std::fprintf(stderr, "%s\n", e.format().c_str());
    return false;
}

// Command-line selectors; false (and a message) if one names no rule.
bool parse_selectors(const std::vector<std::string>& selectors, std::vector<RuleId>& out) {
    for (const std::string& s : selectors) {
        std::vector<RuleId> rules = rules_matching(s);
        if (rules.empty()) {
            print_error("unknown rule `" + s + "`; `armlint rules` lists them");
            return false;
        }
        out.insert(out.end(), rules.begin(), rules.end());
    }
    return true;
}

// The configuration first, then the command line, which wins.
bool build_policy(const CheckSettings& settings, const Config& config, Policy& policy) {
    for (const RuleSetting& r : config.rules) {
        if (r.severity) policy.set_severity(r.rule, *r.severity);
    }
    std::vector<RuleId> select, ignore;
    if (!parse_selectors(settings.select, select) || !parse_selectors(settings.ignore, ignore)) {
        return false;
    }
    if (!settings.select.empty()) {
        policy.select_only(select);
    } else if (config.select) {
        policy.select_only(*config.select);
    }
    policy.turn_off(settings.ignore.empty() ? config.ignore : ignore);
    for (const RuleSetting& r : config.rules) {
        if (!r.severity) policy.turn_off({r.rule});
    }
    policy.per_file_ignores = config.per_file_ignores;
    return true;
}

// Where each gate comes from, so that the exit reason names the flag or the file to change.
Gates build_gates(const CheckSettings& settings, const RunSettings& run) {
    Gates gates;
    gates.exit_zero = settings.exit_zero;
    const std::string in_file = " in " + run.config_note;
    if (!settings.fail_on.empty()) {
        gates.fail_on = *severity_from_name(settings.fail_on);
        gates.fail_on_origin = "--fail-on " + settings.fail_on;
    } else if (run.config.fail_on) {
        gates.fail_on = *run.config.fail_on;
        gates.fail_on_origin =
            fmt::format("fail-on = \"{}\"{}", severity_name(gates.fail_on), in_file);
    }
    if (settings.max_warnings) {
        gates.max_warnings = static_cast<std::size_t>(*settings.max_warnings);
        gates.max_warnings_origin = fmt::format("--max-warnings {}", *settings.max_warnings);
    } else if (run.config.max_warnings) {
        gates.max_warnings = run.config.max_warnings;
        gates.max_warnings_origin =
            fmt::format("max-warnings = {}{}", *gates.max_warnings, in_file);
    }
    return gates;
}

}  // namespace

bool resolve(const CheckSettings& settings, RunSettings& run) {
    run.paths = settings.paths.empty() ? std::vector<std::string>{"."} : settings.paths;
    std::string error;
    if (!parse_outputs(settings.formats, run.outputs, error)) return print_error(error), false;
    if (!read_config(settings, run) || !build_policy(settings, run.config, run.policy)) {
        return false;
    }
    run.gates = build_gates(settings, run);
    run.severity = settings.severity.empty() ? run.config.severity.value_or(Severity::warning)
                                             : *severity_from_name(settings.severity);
    // What can fail the run is always shown: a failing run says why.
    run.policy.lowest_shown = std::min(run.severity, run.gates.lowest_gated());
    return true;
}

}  // namespace armlint::cli
