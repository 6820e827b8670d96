// `armlint check [PATH...]`: check files and directories, print diagnostics in the chosen
// formats, and gate with the exit status.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "armlint/report.hpp"
#include "cli/check_files.hpp"
#include "cli/check_settings.hpp"
#include "cli/commands.hpp"
#include "cli/terminal.hpp"
#include "cli/usage.hpp"
#include "pack/discover.hpp"

namespace armlint::cli {

namespace {

// The reports of every path, unreadable ones in path order with the rest.
std::vector<FileReport> check_paths(const CheckSettings& settings, const RunSettings& run,
                                    const Discovery& found) {
    std::vector<FileReport> reports;
    for (const Unreadable& u : found.unreadable) {
        FileReport r;
        r.path = u.display;
        r.unreadable = true;
        r.read_error = u.reason;
        r.tally.lowest_shown = run.policy.lowest_shown;
        reports.push_back(std::move(r));
    }
    const bool per_file = !run.policy.per_file_ignores.empty();
    auto rules_for = [&](const Input& input) {
        return run.policy.for_file(per_file ? relative_to(input.display, run.config.base_dir) : "");
    };
    for (FileReport& report : check_in_parallel(found.inputs, settings.jobs, rules_for)) {
        reports.push_back(std::move(report));
    }
    std::stable_sort(reports.begin(), reports.end(),
                     [](const FileReport& a, const FileReport& b) { return a.path < b.path; });
    return reports;
}

// A run that found nothing to check passes (a workflow shared by mods with and without
// animations must not fail), but says so: a wrong path would otherwise look like a clean one.
void warn_if_nothing_found(const RunSettings& run, const Discovery& found) {
    if (!found.inputs.empty() || !found.unreadable.empty()) return;
    std::string paths;
    for (const std::string& p : run.paths)
        paths += (paths.empty() ? "" : ", ") + p;
    std::fprintf(stderr,
                 "armlint: warning: no armature files found under %s (a folder is searched for "
                 "*.json files below a folder named `armatures`, and for the configuration's "
                 "`include` globs)\n",
                 paths.c_str());
}

ReportOptions report_options(const CheckSettings& settings, const RunSettings& run,
                             const Summary& summary, const OutputTarget& target) {
    ReportOptions options;
    options.color = target.path.empty() && use_color(settings.color, STDOUT_FILENO);
    options.quiet = settings.quiet;
    // junit's failures agree with the exit status: warnings fail when a gate says so.
    options.fail_on = run.gates.warnings_fail(summary) ? Severity::warning : run.gates.fail_on;
    std::error_code ec;
    options.working_directory = std::filesystem::current_path(ec).string();
    options.repository_root = repository_root(options.working_directory);
    return options;
}

// Every report goes to its target; false when a file could not be written.
bool write_reports(const CheckSettings& settings, const RunSettings& run,
                   const std::vector<FileReport>& reports) {
    const Summary summary = summarize(reports);
    bool statistics_printed = !settings.statistics;
    bool ok = true;
    for (const OutputTarget& target : run.outputs) {
        const std::string text =
            target.format->render(reports, report_options(settings, run, summary, target));
        if (!target.path.empty()) {
            std::string error;
            if (!write_atomically(target.path, text, error)) {
                std::fprintf(stderr, "armlint: cannot write %s: %s\n", target.path.c_str(),
                             error.c_str());
                ok = false;
            }
            continue;
        }
        write_stdout(text);
        if (!statistics_printed && target.format->for_people) {
            write_stdout(render_statistics(reports));
            statistics_printed = true;
        }
    }
    // Machine formats on standard output stay parseable: the table goes to standard error.
    if (!statistics_printed) std::fputs(render_statistics(reports).c_str(), stderr);
    return ok;
}

int run_check(const CheckSettings& settings) {
    if (!paths_are_not_rule_codes(settings.paths)) return kExitUsage;
    RunSettings run;
    if (!resolve(settings, run)) return kExitUsage;
    if (settings.show_settings) {
        write_stdout(describe_settings(settings, run));
        return kExitClean;
    }
    const Discovery found = discover(run.paths, settings.stdin_filename,
                                     {run.config.base_dir, run.config.include, run.config.exclude,
                                      !settings.no_ignore, settings.force_exclude});
    for (const std::string& warning : found.warnings)
        std::fprintf(stderr, "armlint: warning: %s\n", warning.c_str());
    warn_if_nothing_found(run, found);
    const std::vector<FileReport> reports = check_paths(settings, run, found);
    if (!write_reports(settings, run, reports)) {
        std::fputs("armlint: exit 2: a report could not be written\n", stderr);
        return kExitUsage;
    }
    const Outcome outcome = judge(summarize(reports), run.gates);
    if (!outcome.reason.empty()) std::fprintf(stderr, "armlint: %s\n", outcome.reason.c_str());
    return outcome.status;
}

void add_output_options(CLI::App* cmd, CheckSettings& s) {
    cmd->add_option("--format", s.formats,
                    "Output format: " + format_names() +
                        " (default: text). Repeatable: FORMAT=PATH writes that report to PATH, "
                        "at most one goes to standard output")
        ->option_text("FORMAT[=PATH]")
        ->allow_extra_args(false)
        ->check(CLI::Validator([](std::string& value) { return check_format_value(value); },
                               "FORMAT[=PATH]"));
    cmd->add_option("--color", s.color,
                    "Colour text and concise output: auto (a terminal; FORCE_COLOR, "
                    "CLICOLOR_FORCE, NO_COLOR and TERM=dumb are honoured), always or never")
        ->option_text("auto|always|never")
        ->check(CLI::IsMember({"auto", "always", "never"}));
    cmd->add_flag("-q,--quiet", s.quiet, "Print only the diagnostics, no summary line");
    cmd->add_flag("--statistics", s.statistics,
                  "Print the number of diagnostics per rule, at their configured severity");
}

void add_rule_options(CLI::App* cmd, CheckSettings& s) {
    add_list_option(cmd, "--select", s.select, "CODE[,CODE...]",
                    "Only these rules: codes (V401), names (unknown-variable), prefixes (V, V4) "
                    "or ALL");
    add_list_option(cmd, "--ignore", s.ignore, "CODE[,CODE...]",
                    "Not these rules (codes, names or prefixes)");
    cmd->add_option("--severity", s.severity,
                    "The lowest severity reported (default: warning); lower ones are counted "
                    "in the summary, not shown")
        ->option_text("error|warning|info")
        ->check(CLI::IsMember({"error", "warning", "info"}));
    cmd->add_option("--fail-on", s.fail_on, "Exit 1 on errors (default) or also on warnings")
        ->option_text("error|warning")
        ->check(CLI::IsMember({"error", "warning"}));
    cmd->add_option("--max-warnings", s.max_warnings, "Exit 1 when there are more than N warnings")
        ->option_text("N")
        ->check(non_negative_integer());
    cmd->add_flag("--exit-zero", s.exit_zero,
                  "Exit 0 even when there are errors (usage errors and unreadable paths still "
                  "exit 2)");
}

void add_input_options(CLI::App* cmd, CheckSettings& s) {
    cmd->add_option("--stdin-filename", s.stdin_filename,
                    "The name standard input (-) gets in messages")
        ->option_text("NAME");
    cmd->add_option("-j,--jobs", s.jobs,
                    "Check N files at a time; 0 (the default) means one per core; the output is "
                    "the same for every N")
        ->option_text("N")
        ->check(CLI::Range(0u, 1024u));
    cmd->add_option("--config", s.config_path,
                    "Read this configuration file instead of the nearest armlint.toml")
        ->option_text("PATH");
    cmd->add_flag("--no-config", s.no_config, "Read no configuration file");
    cmd->add_flag("--show-settings", s.show_settings,
                  "Print the configuration file used and every resolved setting, then exit "
                  "without checking");
    cmd->add_flag("--no-ignore", s.no_ignore,
                  "Also walk what git ignores, hidden folders and build output (build/, out/, "
                  "bin/, run/)");
    cmd->add_flag("--force-exclude", s.force_exclude,
                  "Apply exclude globs and ignore rules to files named on the command line too");
}

}  // namespace

void write_stdout(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
}

Runner add_check_command(CLI::App& app) {
    auto s = std::make_shared<CheckSettings>();
    CLI::App* cmd = app.add_subcommand("check",
                                       "Check armature files against the grammar and "
                                       "what Forge 1.12.2 does with them");
    cmd->add_option("PATH", s->paths,
                    "Files, directories (every *.json below an `armatures` folder) or - for "
                    "standard input; default: the current directory")
        ->option_text("...");
    add_output_options(cmd, *s);
    add_rule_options(cmd, *s);
    add_input_options(cmd, *s);
    return [s] { return run_check(*s); };
}

}  // namespace armlint::cli
