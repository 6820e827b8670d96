// Merging armlint.toml and the command line into the settings of one `armlint check` run. The
// command line wins: --select and --ignore replace the file's lists, the rest override.
#include <fmt/format.h>

#include <algorithm>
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

// The configuration first, then the command line, which wins. `origins` says, per rule, what
// turned it off or changed its severity (`in_file`: " in armlint.toml").
bool build_policy(const CheckSettings& settings, const Config& config, const std::string& in_file,
                  Policy& policy, std::vector<std::string>& origins) {
    origins.assign(policy.enabled.size(), "");
    auto mark = [&origins](const std::vector<RuleId>& rules, const std::string& why) {
        for (RuleId id : rules)
            origins[static_cast<std::size_t>(id)] = why;
    };
    for (const RuleSetting& r : config.rules) {
        if (!r.severity) continue;
        policy.set_severity(r.rule, *r.severity);
        mark({r.rule}, "[rules]" + in_file);
    }
    std::vector<RuleId> select, ignore;
    if (!parse_selectors(settings.select, select) || !parse_selectors(settings.ignore, ignore)) {
        return false;
    }
    const bool select_given = !settings.select.empty();
    if (select_given || config.select) {
        const std::vector<RuleId>& chosen = select_given ? select : *config.select;
        policy.select_only(chosen);
        for (std::size_t i = 0; i < origins.size(); ++i) {
            if (std::find(chosen.begin(), chosen.end(), static_cast<RuleId>(i)) == chosen.end()) {
                origins[i] = select_given ? "not in --select" : "not in `select`" + in_file;
            }
        }
    }
    const bool ignore_given = !settings.ignore.empty();
    policy.turn_off(ignore_given ? ignore : config.ignore);
    mark(ignore_given ? ignore : config.ignore, ignore_given ? "--ignore" : "`ignore`" + in_file);
    for (const RuleSetting& r : config.rules) {
        if (r.severity) continue;
        policy.turn_off({r.rule});
        mark({r.rule}, "[rules]" + in_file);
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
    if (!read_config(settings, run) || !build_policy(settings, run.config, " in " + run.config_note,
                                                     run.policy, run.rule_origins)) {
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
