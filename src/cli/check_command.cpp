// `armlint check [PATH...]`: check files and directories, print diagnostics in the chosen
// formats, and gate with the exit status.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "armlint/plural.hpp"
#include "armlint/report.hpp"
#include "armlint/utf8.hpp"
#include "cli/check_settings.hpp"
#include "cli/commands.hpp"
#include "cli/fix_files.hpp"
#include "cli/progress.hpp"
#include "cli/terminal.hpp"
#include "cli/usage.hpp"
#include "kinds/registry.hpp"
#include "pack/pipeline.hpp"

namespace armlint::cli {

RunOptions run_options(const CheckSettings& settings, const RunSettings& run,
                       const std::string* stdin_bytes) {
    RunOptions options;
    options.paths = run.paths;
    options.stdin_name = settings.stdin_filename;
    options.stdin_bytes = stdin_bytes;
    options.discovery = {run.config.base_dir, run.config.include,     run.config.exclude,
                         !settings.no_ignore, settings.force_exclude, settings.max_file_size};
    const bool per_file = !run.policy.per_file_ignores.empty();
    const Policy* policy = &run.policy;
    const std::string base = run.config.base_dir;
    options.rules_for = [policy, per_file, base](const Input& input) {
        return policy->for_file(per_file ? relative_to(input.path, base) : "");
    };
    options.jobs = settings.jobs;
    options.asset_folders = settings.asset_folders;
    options.forge =
        *forge_target_from_name(settings.forge.empty() ? run.config.forge : settings.forge);
    options.lowest_shown = run.policy.lowest_shown;
    options.asm_parameters_declared = run.config.asm_parameters.has_value();
    if (run.config.asm_parameters) options.asm_parameters = *run.config.asm_parameters;
    options.max_depth = settings.max_depth;
    return options;
}

namespace {

// A run that found nothing to check passes (a workflow shared by mods with and without
// animations must not fail), but says so: a wrong path would otherwise look like a clean one.
void warn_if_nothing_found(const RunSettings& run, const RunResult& result) {
    if (!result.reports.empty() || result.pack.skipped > 0) return;
    std::string paths;
    for (const std::string& p : run.paths)
        paths += (paths.empty() ? "" : ", ") + p;
    std::fprintf(stderr,
                 "armlint: warning: no armature or ASM files found under %s (a folder is "
                 "searched for *.json files below folders named `armatures` and `asms`, and for "
                 "the configuration's `include` globs; the models below `models` are checked "
                 "with the armatures that use them, or when named as files)\n",
                 paths.c_str());
}

// After the summary, what the run read of the packs, when it read more than armatures.
std::string pack_line(const PackSummary& pack) {
    if (pack.read_of(FileKind::block_model) == 0 && pack.archives == 0 && pack.matched == 0) {
        return {};
    }
    // Every kind the registry knows, in its order.
    std::string counts;
    for (const kinds::Kind& kind : kinds::all_kinds()) {
        const std::size_t n = pack.read_of(kind.id);
        if (n == 0 && !kind.counted_when_none) continue;
        counts += (counts.empty() ? "" : ", ") + counted(n, kind.noun);
    }
    std::string line = "pack: " + counts + " read; " + std::to_string(pack.matched) +
                       " checked against their model";
    if (pack.archives > 0) line += "; " + counted(pack.archives, "archive") + " read in place";
    return line + "\n";
}

ReportOptions report_options(const CheckSettings& settings, const RunSettings& run,
                             const Summary& summary, const OutputTarget& target) {
    ReportOptions options;
    options.color = target.path.empty() && use_color(settings.color, STDOUT_FILENO);
    options.quiet = settings.quiet;
    options.fix_hint = !settings.fix && !settings.diff;
    // junit's failures agree with the exit status: warnings fail when a gate says so.
    options.fail_on = run.gates.warnings_fail(summary) ? Severity::warning : run.gates.fail_on;
    std::error_code ec;
    options.working_directory = std::filesystem::current_path(ec).string();
    options.repository_root = repository_root(options.working_directory);
    options.skipped = summary.skipped;
    return options;
}

// Every report goes to its target; false when a file could not be written. `to_stderr`: what
// would go to standard output goes to standard error (standard output holds fixed text).
bool write_reports(const CheckSettings& settings, const RunSettings& run,
                   const std::vector<FileReport>& reports, const std::string& pack, bool to_stderr,
                   std::size_t skipped) {
    auto out = [to_stderr](const std::string& text) {
        if (to_stderr) {
            std::fputs(text.c_str(), stderr);
        } else {
            write_stdout(text);
        }
    };
    const Summary summary = summarize(reports, skipped);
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
        out(text);
        if (target.format->for_people && !settings.quiet) out(pack);
        if (!statistics_printed && target.format->for_people) {
            out(render_statistics(reports));
            statistics_printed = true;
        }
    }
    // Machine formats on standard output stay parseable: the table goes to standard error.
    if (!statistics_printed) std::fputs(render_statistics(reports).c_str(), stderr);
    return ok;
}

// The reports of a --fix or --diff run and the files fixed that have nothing left to report.
std::vector<FileReport> with_fixed_unreported(const RunResult& result) {
    std::vector<FileReport> all = result.reports;
    all.insert(all.end(), result.fixed_unreported.begin(), result.fixed_unreported.end());
    return all;
}

// ARMLINT_TIMINGS=1: how long each phase of the run took, on standard error (bench/README.md).
void print_timings(const std::vector<std::pair<const char*, double>>& timings,
                   std::chrono::steady_clock::time_point output_started) {
    if (std::getenv("ARMLINT_TIMINGS") == nullptr) return;
    const double output =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - output_started).count();
    std::string line = "armlint: timings:";
    for (const auto& [phase, seconds] : timings)
        line += fmt::format(" {} {:.2f} ms;", phase, seconds * 1e3);
    line += fmt::format(" output {:.2f} ms\n", output * 1e3);
    std::fputs(line.c_str(), stderr);
}

int run_check_command(const CheckSettings& settings) {
    RunSettings run;
    if (!resolve(settings, run)) return kExitUsage;
    if (settings.show_settings) {
        write_stdout(describe_settings(settings, run));
        return kExitClean;
    }
    std::string stdin_bytes;
    const bool from_stdin = std::find(run.paths.begin(), run.paths.end(), "-") != run.paths.end();
    // One byte more than the limit is enough to know that standard input is over it.
    if (from_stdin) {
        const std::uint64_t limit = std::min<std::uint64_t>(settings.max_file_size, SIZE_MAX - 1);
        stdin_bytes = read_stream(stdin, settings.stdin_filename, limit + 1)->bytes();
    }
    RunOptions options = run_options(settings, run, from_stdin ? &stdin_bytes : nullptr);
    options.fix = settings.fix || settings.diff;
    options.unsafe_fixes = settings.unsafe_fixes;
    if (settings.diff) {
        const RunResult would = run_check(options);
        const FixResults fixes = settle_fixes(with_fixed_unreported(would), false);
        write_stdout(fixes.diff);
        std::fputs(("armlint: " + fixed_line(fixes, true)).c_str(), stderr);
        return fixes.fixed > 0 ? kExitErrors : kExitClean;
    }
    // --fix: each file is fixed as it is checked, in one run, and reported as fixed.
    if (settings.fix) options.write_fixed = write_fixed_file;
    // Kept past the return: main ends the process without freeing it (main.cpp, end()).
    static RunResult result;
    {
        Progress progress;
        if (progress.enabled()) {
            options.progress = [&](std::size_t done, std::size_t total) {
                progress.update(done, total);
            };
        }
        result = run_check(options);
    }
    std::optional<FixResults> fixes;
    if (settings.fix) {
        fixes = settle_fixes(with_fixed_unreported(result), true);
        if (from_stdin) write_stdout(fixes->standard_input.value_or(stdin_bytes));
    }
    for (const std::string& warning : result.discovery.warnings)
        std::fprintf(stderr, "armlint: warning: %s\n", warning.c_str());
    warn_if_nothing_found(run, result);
    const std::vector<FileReport>& reports = result.reports;
    const auto output_started = std::chrono::steady_clock::now();
    std::string after_summary = pack_line(result.pack);
    if (fixes) after_summary += fixed_line(*fixes, false);
    if (!write_reports(settings, run, reports, after_summary, fixes && from_stdin,
                       result.pack.skipped)) {
        std::fputs("armlint: exit 2: a report could not be written\n", stderr);
        return kExitUsage;
    }
    print_timings(result.timings, output_started);
    const bool people_see_it =
        std::any_of(run.outputs.begin(), run.outputs.end(),
                    [](const auto& t) { return t.path.empty() && t.format->for_people; });
    // A machine format on standard output stays parseable: the count goes to standard error.
    if (fixes && !people_see_it && !settings.quiet) {
        std::fputs(fixed_line(*fixes, false).c_str(), stderr);
    }
    if (fixes && fixes->write_failed) {
        std::fputs("armlint: exit 2: a fixed file could not be written\n", stderr);
        return kExitUsage;
    }
    const Outcome outcome = judge(summarize(reports), run.gates);
    if (!outcome.reason.empty()) std::fprintf(stderr, "armlint: %s\n", outcome.reason.c_str());
    return outcome.status;
}

void add_output_options(Command& cmd, CheckSettings& s) {
    cmd.option("--format", s.formats,
               "Output format: " + format_names() +
                   " (default: text). Repeatable: FORMAT=PATH writes that report to PATH, "
                   "at most one goes to standard output")
        .text("FORMAT[=PATH]")
        .one_value_each()
        .check({[](std::string& value) { return check_format_value(value); }, "FORMAT[=PATH]"});
    cmd.option("--color", s.color,
               "Colour text and concise output: auto (a terminal; FORCE_COLOR, "
               "CLICOLOR_FORCE, NO_COLOR and TERM=dumb are honoured), always or never")
        .text("auto|always|never")
        .one_of({"auto", "always", "never"});
    cmd.flag("-q,--quiet", s.quiet, "Print only the diagnostics, no summary line");
    cmd.flag("--statistics", s.statistics,
             "Print the number of diagnostics per rule, at their configured severity");
}

void add_fix_options(Command& cmd, CheckSettings& s) {
    cmd.flag("--fix", s.fix,
             "Apply the safe fixes to the files in place (atomically; archive members are "
             "never changed; with - the fixed text goes to standard output), then report "
             "what is left");
    cmd.flag("--diff", s.diff,
             "Print the fixes as a unified diff (for patch -p0 or git apply -p0) and change "
             "nothing; exit 1 when there is something to fix");
    cmd.flag("--unsafe-fixes", s.unsafe_fixes,
             "With --fix or --diff, apply the unsafe fixes too (renaming a name to the one "
             "it is closest to, clamping a weight)");
}

void add_rule_options(Command& cmd, CheckSettings& s) {
    add_list_option(cmd, "--select", s.select, "CODE[,CODE...]",
                    "Only these rules: codes (V401), names (unknown-variable), prefixes (V, V4) "
                    "or ALL");
    add_list_option(cmd, "--ignore", s.ignore, "CODE[,CODE...]",
                    "Not these rules (codes, names or prefixes)");
    cmd.option("--severity", s.severity,
               "The lowest severity reported (default: warning); lower ones are counted "
               "in the summary, not shown")
        .text("error|warning|info")
        .one_of({"error", "warning", "info"});
    cmd.option("--fail-on", s.fail_on, "Exit 1 on errors (default) or also on warnings")
        .text("error|warning")
        .one_of({"error", "warning"});
    cmd.option("--max-warnings", s.max_warnings, "Exit 1 when there are more than N warnings")
        .text("N")
        .check(non_negative_integer());
    cmd.flag("--exit-zero", s.exit_zero,
             "Exit 0 even when there are errors (usage errors and unreadable paths still "
             "exit 2)");
}

void add_input_options(Command& cmd, CheckSettings& s) {
    cmd.option("--stdin-filename", s.stdin_filename, "The name standard input (-) gets in messages")
        .text("NAME");
    cmd.option("-j,--jobs", s.jobs,
               "Check N files at a time; 0 (the default) means one per core; the output is "
               "the same for every N")
        .text("N")
        .in_range(0u, 1024u);
    cmd.option("--config", s.config_path,
               "Read this configuration file instead of the nearest armlint.toml")
        .text("PATH");
    cmd.flag("--no-config", s.no_config, "Read no configuration file");
    cmd.flag("--show-settings", s.show_settings,
             "Print the configuration file used and every resolved setting, then exit "
             "without checking");
    cmd.flag("--no-ignore", s.no_ignore,
             "Also walk what git ignores, hidden folders and build output (build/, out/, "
             "bin/, run/)");
    cmd.flag("--force-exclude", s.force_exclude,
             "Apply exclude globs and ignore rules to files named on the command line too");
}

void add_pack_options(Command& cmd, CheckSettings& s) {
    cmd.option("--assets", s.asset_folders,
               "An extracted assets/ folder (vanilla's, a dependency's) where model parents "
               "outside the pack are looked up; repeatable")
        .text("DIR")
        .one_value_each()
        .existing_directory();
    cmd.option("--forge", s.forge,
               "The Minecraft version whose Forge the files are for (default 1.12.2; "
               "configuration key `forge`)")
        .text("1.10|1.11|1.11.2|1.12|1.12.2")
        .one_of({"1.10", "1.10.2", "1.11", "1.11.2", "1.12", "1.12.1", "1.12.2"});
    cmd.option("--max-file-size", s.max_file_size,
               "The largest archive member (or standard input) read, in bytes (default 64 "
               "MiB); larger ones are reported, not read")
        .text("BYTES");
    cmd.option("--max-depth", s.max_depth,
               "The deepest nesting under `joints` and `clips` accepted (default 1000); "
               "deeper values are reported (S008)")
        .text("N")
        .in_range(std::size_t{1}, std::numeric_limits<std::size_t>::max() / 2);
}

}  // namespace

void print_error(const std::string& message) {
    std::fprintf(stderr, "armlint: %s\n", printable(message).c_str());
}

void write_stdout(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
}

Runner add_check_command(Parser& parser) {
    auto s = std::make_shared<CheckSettings>();
    Command cmd = parser.add_command(
        "check",
        "Check armatures (armatures/), animation state machines (asms/) and the block models "
        "they use (models/) against the grammar and what Forge 1.12.2 does with them");
    cmd.option("PATH", s->paths,
               "Files (an armature, an ASM or a model), directories (every *.json below an "
               "`armatures` or `asms` folder, with the models below `models` they need), "
               ".jar or .zip archives, or - for standard input; default: the current "
               "directory")
        .text("...");
    add_output_options(cmd, *s);
    add_fix_options(cmd, *s);
    add_rule_options(cmd, *s);
    add_input_options(cmd, *s);
    add_pack_options(cmd, *s);
    return [s, cmd](const CommandLine& args) {
        for (std::string& given : cmd.given())
            s->given.insert(std::move(given));
        if (!paths_are_not_rule_codes(cmd, args, s->paths)) return kExitUsage;
        return run_check_command(*s);
    };
}

}  // namespace armlint::cli
