// `armlint check --show-settings`: which configuration file a run reads and what every setting
// resolves to, after the file and the command line are merged. Nothing is checked.
#include <fmt/format.h>

#include <thread>

#include "cli/check_settings.hpp"

namespace armlint::cli {

namespace {

std::string quoted_list(const std::vector<std::string>& items) {
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i)
        out += fmt::format("{}\"{}\"", i == 0 ? "" : ", ", items[i]);
    return out + "]";
}

std::string codes(const std::vector<RuleId>& rules) {
    std::vector<std::string> names;
    for (RuleId id : rules)
        names.emplace_back(rule_info(id).code);
    return quoted_list(names);
}

std::string formats(const RunSettings& run) {
    std::vector<std::string> items;
    for (const OutputTarget& t : run.outputs) {
        items.push_back(std::string(t.format->name) + (t.path.empty() ? "" : "=" + t.path));
    }
    return quoted_list(items);
}

std::string jobs(unsigned jobs) {
    if (jobs != 0) return std::to_string(jobs);
    return fmt::format("0  # one per core: {}", std::max(1u, std::thread::hardware_concurrency()));
}

std::string rules_section(const RunSettings& run) {
    const Policy& policy = run.policy;
    std::string out = "\n[rules]  # every rule: its severity in this run, or \"off\"\n";
    out +=
        "# after its name, what set it (the configuration file, --select, --ignore); none: its "
        "default\n";
    for (const Rule& r : all_rules()) {
        const auto index = static_cast<std::size_t>(r.id);
        const std::string level =
            policy.enabled[index] ? std::string(severity_name(policy.severity[index])) : "off";
        const std::string& origin = run.rule_origins[index];
        out += fmt::format("{} = {:<10} # {}{}\n", r.code, "\"" + level + "\"", r.name,
                           origin.empty() ? "" : " (" + origin + ")");
    }
    return out;
}

// Where one setting came from, as the comment line before it: the command line (`flag`), the
// configuration file (`key`), or the default.
class Origins {
  public:
    Origins(const CheckSettings& settings, const RunSettings& run)
        : settings_(settings), run_(run) {}

    std::string of(std::string_view flag, std::string_view key = {}) const {
        if (!flag.empty() && settings_.given.contains(flag)) {
            return flag.starts_with('-') ? fmt::format("# from: the command line ({})\n", flag)
                                         : "# from: the command line\n";
        }
        if (!key.empty() && run_.config.keys.contains(key)) {
            return fmt::format("# from: the configuration file {}\n", run_.config_note);
        }
        return "# from: the default\n";
    }

  private:
    const CheckSettings& settings_;
    const RunSettings& run_;
};

std::string select_list(const CheckSettings& settings, const Config& config) {
    if (!settings.select.empty()) return quoted_list(settings.select);
    return config.select ? quoted_list(config.select_written) : quoted_list({"ALL"});
}

std::string ignore_list(const CheckSettings& settings, const Config& config) {
    return quoted_list(settings.ignore.empty() ? config.ignore_written : settings.ignore);
}

std::string per_file_ignores(const Origins& origins, const Policy& policy) {
    std::string out = "\n" + origins.of("", "per-file-ignores") + "[per-file-ignores]\n";
    for (const PerFileIgnore& p : policy.per_file_ignores)
        out += fmt::format("\"{}\" = {}\n", p.glob, codes(p.rules));
    return out;
}

}  // namespace

std::string describe_settings(const CheckSettings& settings, const RunSettings& run) {
    const Gates& gates = run.gates;
    const Origins origins(settings, run);
    std::string out = fmt::format("# configuration file: {}\n", run.config_note);
    out +=
        "# Each setting follows a line that says where it came from: the command line, the "
        "configuration file or the default.\n";
    out += origins.of("PATH") + fmt::format("paths = {}\n", quoted_list(run.paths));
    out += origins.of("--format") + fmt::format("format = {}\n", formats(run));
    out += origins.of("--severity", "severity") +
           fmt::format("severity = \"{}\"\n", severity_name(run.severity));
    if (run.policy.lowest_shown < run.severity) {
        out += fmt::format("# {}s are shown too: they can fail the run\n",
                           severity_name(run.policy.lowest_shown));
    }
    out += origins.of("--fail-on", "fail-on") +
           fmt::format("fail-on = \"{}\"\n", severity_name(gates.fail_on));
    out += origins.of("--max-warnings", "max-warnings");
    out += gates.max_warnings ? fmt::format("max-warnings = {}\n", *gates.max_warnings)
                              : "# max-warnings is not set\n";
    out += origins.of("--exit-zero") + fmt::format("exit-zero = {}\n", gates.exit_zero);
    out +=
        origins.of("", "include") + fmt::format("include = {}\n", quoted_list(run.config.include));
    out += origins.of("", "asm-parameters");
    out += run.config.asm_parameters
               ? fmt::format("asm-parameters = {}\n", quoted_list(*run.config.asm_parameters))
               : std::string(
                     "# asm-parameters: not declared (undefined ones are listed as infos, A711)\n");
    out +=
        origins.of("", "exclude") + fmt::format("exclude = {}\n", quoted_list(run.config.exclude));
    out += origins.of("--no-ignore") + fmt::format("no-ignore = {}\n", settings.no_ignore);
    out +=
        origins.of("--force-exclude") + fmt::format("force-exclude = {}\n", settings.force_exclude);
    out += origins.of("--jobs") + fmt::format("jobs = {}\n", jobs(settings.jobs));
    out += origins.of("--color") + fmt::format("color = \"{}\"\n", settings.color);
    out += origins.of("--select", "select") +
           fmt::format("select = {}\n", select_list(settings, run.config));
    out += origins.of("--ignore", "ignore") +
           fmt::format("ignore = {}\n", ignore_list(settings, run.config));
    out +=
        origins.of("--forge", "forge") +
        fmt::format("forge = \"{}\"\n", settings.forge.empty() ? run.config.forge : settings.forge);
    out +=
        origins.of("--assets") + fmt::format("assets = {}\n", quoted_list(settings.asset_folders));
    out += origins.of("--max-depth") + fmt::format("max-depth = {}\n", settings.max_depth);
    out += origins.of("--max-file-size") +
           fmt::format("max-file-size = {}  # bytes\n", settings.max_file_size);
    out += origins.of("--stdin-filename") +
           fmt::format("stdin-filename = \"{}\"\n", settings.stdin_filename);
    out += origins.of("--quiet") + fmt::format("quiet = {}\n", settings.quiet);
    out += origins.of("--statistics") + fmt::format("statistics = {}\n", settings.statistics);
    out += origins.of("--fix") + fmt::format("fix = {}\n", settings.fix);
    out += origins.of("--diff") + fmt::format("diff = {}\n", settings.diff);
    out += origins.of("--unsafe-fixes") + fmt::format("unsafe-fixes = {}\n", settings.unsafe_fixes);
    return out + rules_section(run) + per_file_ignores(origins, run.policy);
}

}  // namespace armlint::cli
