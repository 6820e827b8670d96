// `--format concise`, and `--statistics`.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "armlint/report.hpp"

namespace armlint {

std::string render_concise(const std::vector<FileReport>& reports, bool quiet) {
    std::string out;
    for (const FileReport& report : reports) {
        if (report.unreadable) {
            out += fmt::format("{}: error: cannot read the file: {}\n", report.path,
                               report.read_error);
        }
        for (const Diagnostic& d : report.diagnostics) {
            out += fmt::format("{}:{}:{}: {}[{}]: {}\n", report.path, d.location.start.line,
                               d.location.start.column, severity_name(d.severity),
                               rule_info(d.rule).code, valid_utf8(d.message));
        }
    }
    if (!quiet) out += summary_line(summarize(reports)) + "\n";
    return out;
}

std::string render_statistics(const std::vector<FileReport>& reports) {
    std::map<RuleId, std::size_t> counts;
    for (const FileReport& report : reports) {
        for (const Diagnostic& d : report.diagnostics)
            ++counts[d.rule];
    }
    std::vector<std::pair<RuleId, std::size_t>> rows(counts.begin(), counts.end());
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string out;
    for (const auto& [rule, count] : rows) {
        const Rule& r = rule_info(rule);
        out +=
            fmt::format("{:>6}  {}  {:<26} {}\n", count, r.code, r.name, severity_name(r.severity));
    }
    return out;
}

}  // namespace armlint
