// `--format concise`, and `--statistics`.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "armlint/report.hpp"
#include "report/palette.hpp"

namespace armlint {

std::string render_concise(const std::vector<FileReport>& reports, const ReportOptions& options) {
    const Palette& p = palette(options.color);
    std::string out;
    for (const FileReport& report : reports) {
        if (report.unreadable) {
            out += fmt::format("{}{}:{} {}error{}: {}\n", p.bold, report.path, p.reset, p.red,
                               p.reset, unreadable_message(report));
        }
        for (const Diagnostic& d : report.diagnostics) {
            out += fmt::format("{}{}:{}:{}:{} {}{}[{}]{}: {}\n", p.bold, report.path,
                               d.location.start.line, d.location.start.column, p.reset,
                               p.of(d.severity), severity_name(d.severity), rule_info(d.rule).code,
                               p.reset, valid_utf8(d.message));
            // The one line says it too: nothing after it was checked.
            if (d.stops_reading) {
                out.pop_back();
                out += " (armlint cannot read past it: the rest of the file is not checked)\n";
            }
        }
        if (const std::string line = not_shown_line(report); !line.empty()) {
            out += fmt::format("{}{}:{} {}\n", p.bold, report.path, p.reset, line);
        }
    }
    if (!options.quiet) {
        out += summary_line(summarize(reports, options.skipped)) + "\n";
        if (const std::string line = fixable_line(reports); options.fix_hint && !line.empty()) {
            out += line + "\n";
        }
    }
    return out;
}

std::string render_statistics(const std::vector<FileReport>& reports) {
    // Every diagnostic the policy kept, shown or not, at the severity the policy gave it.
    std::map<RuleId, std::pair<std::size_t, Severity>> counts;
    for (const FileReport& report : reports) {
        for (const Tally::RuleCount& c : report.tally.by_rule) {
            auto& [n, severity] = counts[c.rule];
            n += c.count;
            severity = c.severity;
        }
    }
    std::vector<std::pair<RuleId, std::pair<std::size_t, Severity>>> rows(counts.begin(),
                                                                          counts.end());
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.second.first > b.second.first; });
    std::size_t width = 26;  // the name column: as wide as the longest name shown
    for (const auto& [rule, entry] : rows)
        width = std::max(width, rule_info(rule).name.size());
    std::string out;
    for (const auto& [rule, entry] : rows) {
        const Rule& r = rule_info(rule);
        out += fmt::format("{:>6}  {}  {:<{}} {}\n", entry.first, r.code, r.name, width,
                           severity_name(entry.second));
    }
    return out;
}

}  // namespace armlint
