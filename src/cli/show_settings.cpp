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

std::string rules_table(const Policy& policy) {
    std::string out = "\n[rules]  # every rule: its severity in this run, or \"off\"\n";
    for (const Rule& r : all_rules()) {
        const auto index = static_cast<std::size_t>(r.id);
        const std::string level =
            policy.enabled[index] ? std::string(severity_name(policy.severity[index])) : "off";
        out += fmt::format("{} = {:<10} # {}\n", r.code, "\"" + level + "\"", r.name);
    }
    if (policy.per_file_ignores.empty()) return out;
    out += "\n[per-file-ignores]\n";
    for (const PerFileIgnore& p : policy.per_file_ignores)
        out += fmt::format("\"{}\" = {}\n", p.glob, codes(p.rules));
    return out;
}

}  // namespace

std::string describe_settings(const CheckSettings& settings, const RunSettings& run) {
    const Gates& gates = run.gates;
    std::string out = fmt::format("# configuration file: {}\n", run.config_note);
    out += fmt::format("paths = {}\n", quoted_list(run.paths));
    out += fmt::format("format = {}\n", formats(run));
    out += fmt::format("severity = \"{}\"\n", severity_name(run.severity));
    if (run.policy.lowest_shown < run.severity) {
        out += fmt::format("# {}s are shown too: they can fail the run\n",
                           severity_name(run.policy.lowest_shown));
    }
    out += fmt::format("fail-on = \"{}\"\n", severity_name(gates.fail_on));
    out += gates.max_warnings ? fmt::format("max-warnings = {}\n", *gates.max_warnings)
                              : "# max-warnings is not set\n";
    out += fmt::format("exit-zero = {}\n", gates.exit_zero);
    out += fmt::format("include = {}\n", quoted_list(run.config.include));
    out += run.config.asm_parameters
               ? fmt::format("asm-parameters = {}\n", quoted_list(*run.config.asm_parameters))
               : std::string(
                     "# asm-parameters: not declared (undefined ones are listed as infos, A711)\n");
    out += fmt::format("exclude = {}\n", quoted_list(run.config.exclude));
    out += fmt::format("no-ignore = {}\n", settings.no_ignore);
    out += fmt::format("force-exclude = {}\n", settings.force_exclude);
    out += fmt::format("jobs = {}\n", jobs(settings.jobs));
    out += fmt::format("color = \"{}\"\n", settings.color);
    return out + rules_table(run.policy);
}

}  // namespace armlint::cli
