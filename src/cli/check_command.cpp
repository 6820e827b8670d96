// `armlint check [PATH...]`: check files and directories, print diagnostics in the chosen
// format, and gate with the exit status.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "armlint/policy.hpp"
#include "armlint/report.hpp"
#include "cli/commands.hpp"
#include "cli/config.hpp"
#include "cli/progress.hpp"
#include "pack/pipeline.hpp"

namespace armlint::cli {

namespace {

struct CheckSettings {
    std::vector<std::string> paths;
    std::string format = "text";
    std::string color = "auto";
    std::string stdin_filename = "<stdin>";
    bool quiet = false;
    unsigned jobs = 0;  // 0: one per core
    std::string config_path;
    bool no_config = false;
    std::vector<std::string> select;
    std::vector<std::string> ignore;
    std::string fail_on;
    std::optional<std::size_t> max_warnings;
    bool statistics = false;
    bool no_ignore = false;
    bool force_exclude = false;
    std::uint64_t max_file_size = 64ull << 20;
    std::vector<std::string> asset_folders;
    std::string forge;
};

bool use_color(const std::string& choice) {
    if (choice == "always") return true;
    if (choice == "never") return false;
    const char* no_color = std::getenv("NO_COLOR");
    return isatty(STDOUT_FILENO) && (no_color == nullptr || *no_color == '\0');
}

// Reads the configuration the settings ask for (or the nearest one). False: it has mistakes,
// which are printed.
bool read_config(const CheckSettings& settings, Config& config) {
    if (settings.no_config) return true;
    std::optional<std::string> path = settings.config_path;
    if (settings.config_path.empty()) path = find_config(".");
    if (!path) return true;
    if (!std::filesystem::is_regular_file(*path)) {
        std::fprintf(stderr, "armlint: cannot read the configuration %s\n", path->c_str());
        return false;
    }
    std::vector<ConfigError> errors;
    if (load_config(*path, config, errors)) return true;
    for (const ConfigError& e : errors)
        std::fprintf(stderr, "%s\n", e.format().c_str());
    return false;
}

// Command-line selectors; false (and a message) if one names no rule.
bool parse_selectors(const std::vector<std::string>& selectors, std::vector<RuleId>& out) {
    for (const std::string& s : selectors) {
        std::vector<RuleId> rules = rules_matching(s);
        if (rules.empty()) {
            std::fprintf(stderr, "armlint: unknown rule `%s`; `armlint rules` lists them\n",
                         s.c_str());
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

std::string render(const CheckSettings& settings, const std::vector<FileReport>& reports,
                   Severity fail_on) {
    const std::string& f = settings.format;
    if (f == "json") return render_json(reports);
    if (f == "concise") return render_concise(reports, settings.quiet);
    if (f == "sarif") return render_sarif(reports);
    if (f == "github") return render_github(reports);
    if (f == "junit") return render_junit(reports, fail_on);
    return render_text(reports, {use_color(settings.color), settings.quiet});
}

// After the summary, what the run read of the packs, when it read more than armatures.
std::string pack_line(const PackSummary& pack) {
    if (pack.models_read == 0 && pack.archives == 0 && pack.matched == 0) return {};
    auto count = [](std::size_t n, const char* word) {
        return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
    };
    std::string line = "pack: " + count(pack.armatures - pack.state_machines, "armature");
    if (pack.state_machines > 0) line += ", " + count(pack.state_machines, "state machine");
    line += ", " + count(pack.models_read, "model") + " read; " + std::to_string(pack.matched) +
            " checked against their model";
    if (pack.archives > 0) line += "; " + count(pack.archives, "archive") + " read in place";
    return line + "\n";
}

int exit_status(const Summary& summary, Severity fail_on, std::optional<std::size_t> max_warnings) {
    if (summary.unreadable > 0) return kExitUsage;
    if (summary.errors > 0) return kExitErrors;
    if (fail_on == Severity::warning && summary.warnings > 0) return kExitErrors;
    if (max_warnings && summary.warnings > *max_warnings) return kExitErrors;
    return kExitClean;
}

int run_check(const CheckSettings& settings) {
    Config config;
    Policy policy;
    if (!read_config(settings, config) || !build_policy(settings, config, policy)) {
        return kExitUsage;
    }
    RunOptions run;
    run.paths = settings.paths;
    if (run.paths.empty()) run.paths.push_back(".");
    run.stdin_name = settings.stdin_filename;
    std::string stdin_bytes;
    if (std::find(run.paths.begin(), run.paths.end(), "-") != run.paths.end()) {
        stdin_bytes = read_stream(stdin, settings.stdin_filename)->bytes();
        run.stdin_bytes = &stdin_bytes;
    }
    run.discovery = {config.base_dir,     config.include,         config.exclude,
                     !settings.no_ignore, settings.force_exclude, settings.max_file_size};
    const bool per_file = !policy.per_file_ignores.empty();
    run.rules_for = [&](const Input& input) {
        return policy.for_file(per_file ? relative_to(input.path, config.base_dir) : "");
    };
    run.jobs = settings.jobs;
    run.asset_folders = settings.asset_folders;
    run.forge = *forge_target_from_name(settings.forge.empty() ? config.forge : settings.forge);
    RunResult result;
    {
        Progress progress;
        if (progress.enabled()) {
            run.progress = [&](std::size_t done, std::size_t total) {
                progress.update(done, total);
            };
        }
        result = run_check(run);
    }
    for (const std::string& warning : result.discovery.warnings)
        std::fprintf(stderr, "armlint: warning: %s\n", warning.c_str());
    const std::vector<FileReport>& reports = result.reports;
    Severity fail_on = config.fail_on.value_or(Severity::error);
    if (!settings.fail_on.empty()) fail_on = *severity_from_name(settings.fail_on);
    std::string out = render(settings, reports, fail_on);
    const bool for_people = settings.format == "text" || settings.format == "concise";
    if (for_people && !settings.quiet) out += pack_line(result.pack);
    write_stdout(out);
    if (settings.statistics) {
        const std::string table = render_statistics(reports);
        const bool for_people = settings.format == "text" || settings.format == "concise";
        std::fputs(table.c_str(), for_people ? stdout : stderr);
    }
    return exit_status(summarize(reports), fail_on,
                       settings.max_warnings ? settings.max_warnings : config.max_warnings);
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
    cmd->add_option("paths", s->paths,
                    "Files, directories (every *.json below an `armatures` folder) or - for "
                    "standard input; default: the current directory");
    cmd->add_option("--format", s->format, "Output format")
        ->check(CLI::IsMember({"text", "concise", "json", "sarif", "github", "junit"}))
        ->capture_default_str();
    cmd->add_option("--color", s->color, "Colour the text output")
        ->check(CLI::IsMember({"auto", "always", "never"}))
        ->capture_default_str();
    cmd->add_option("--stdin-filename", s->stdin_filename,
                    "The name to use for standard input in messages");
    cmd->add_flag("-q,--quiet", s->quiet, "Print only the diagnostics, no summary");
    cmd->add_option("-j,--jobs", s->jobs,
                    "Files checked in parallel (default: one per core); output order is the same")
        ->check(CLI::Range(0u, 1024u));
    cmd->add_option("--config", s->config_path, "Read this armlint.toml instead of the nearest");
    cmd->add_flag("--no-config", s->no_config, "Read no configuration file");
    cmd->add_option("--select", s->select, "Only these rules (codes, names or prefixes)")
        ->delimiter(',')
        ->allow_extra_args(false);
    cmd->add_option("--ignore", s->ignore, "Not these rules (codes, names or prefixes)")
        ->delimiter(',')
        ->allow_extra_args(false);
    cmd->add_option("--fail-on", s->fail_on, "Exit 1 on errors (default) or also on warnings")
        ->check(CLI::IsMember({"error", "warning"}));
    cmd->add_option("--max-warnings", s->max_warnings, "Exit 1 when there are more warnings");
    cmd->add_flag("--statistics", s->statistics, "Print the number of diagnostics per rule");
    cmd->add_flag("--no-ignore", s->no_ignore,
                  "Also walk what git ignores, hidden folders and build output (build/, out/, "
                  "bin/, run/)");
    cmd->add_flag("--force-exclude", s->force_exclude,
                  "Apply exclude globs and ignore rules to files named on the command line too");
    cmd->add_option("--max-file-size", s->max_file_size,
                    "Largest archive member (or standard input) read, in bytes")
        ->capture_default_str();
    cmd->add_option("--assets", s->asset_folders,
                    "An extracted assets/ folder (vanilla's, a dependency's) where model parents "
                    "outside the pack are looked up; repeatable")
        ->allow_extra_args(false);
    cmd->add_option("--forge", s->forge,
                    "The Minecraft version whose Forge the files are for: 1.10, 1.11, 1.11.2, "
                    "1.12 or 1.12.2 (default; configuration key `forge`)")
        ->check(CLI::IsMember({"1.10", "1.10.2", "1.11", "1.11.2", "1.12", "1.12.1", "1.12.2"}));
    return [s] { return run_check(*s); };
}

}  // namespace armlint::cli
