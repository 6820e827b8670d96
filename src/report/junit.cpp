// `--format junit`: JUnit XML for GitLab and Jenkins test reports.
#include <fmt/format.h>

#include <algorithm>

#include "armlint/report.hpp"
#include "report/escape.hpp"

namespace armlint {

namespace {

std::string headline(const std::string& path, const Diagnostic& d) {
    return fmt::format("{}:{}:{}: {}[{}]: {}", path, d.location.start.line, d.location.start.column,
                       severity_name(d.severity), rule_info(d.rule).code, d.message);
}

std::string details(const std::string& path, const Diagnostic& d) {
    std::string text = headline(path, d);
    if (!d.help.empty()) text += "\nhelp: " + d.help;
    if (!d.note.empty()) text += "\nnote: " + d.note;
    return text;
}

std::string testcase(const FileReport& report, Severity fail_on, std::size_t& failures) {
    std::string body;
    std::string other;
    if (report.unreadable) {
        body +=
            fmt::format("      <error message=\"{}\"/>\n", escape_xml(unreadable_message(report)));
    }
    for (const Diagnostic& d : report.diagnostics) {
        if (d.severity >= fail_on) {
            ++failures;
            body += fmt::format("      <failure type=\"{}\" message=\"{}\">{}</failure>\n",
                                rule_info(d.rule).code, escape_xml(headline(report.path, d)),
                                escape_xml(details(report.path, d)));
        } else {
            other += details(report.path, d) + "\n";
        }
    }
    // Diagnostics over the cap: a failure when some of them fail the build, so that the
    // failures agree with the exit status; otherwise a line in system-out.
    if (const std::string line = not_shown_line(report); !line.empty()) {
        std::size_t failing_hidden = 0;
        for (Severity s : {Severity::error, Severity::warning, Severity::info}) {
            if (s < fail_on || s < report.tally.lowest_shown) continue;
            std::size_t shown = 0;
            for (const Diagnostic& d : report.diagnostics)
                shown += d.severity == s ? 1 : 0;
            failing_hidden += report.tally.of(s) - std::min(report.tally.of(s), shown);
        }
        if (failing_hidden > 0) {
            ++failures;
            body += fmt::format("      <failure type=\"armlint\" message=\"{}\"/>\n",
                                escape_xml(report.path + ": " + line));
        } else {
            other += report.path + ": " + line + "\n";
        }
    }
    if (!other.empty())
        body += fmt::format("      <system-out>{}</system-out>\n", escape_xml(other));
    std::string open = fmt::format("    <testcase classname=\"armlint\" name=\"{}\" file=\"{}\"",
                                   escape_xml(report.path), escape_xml(report.path));
    if (body.empty()) return open + "/>\n";
    return open + ">\n" + body + "    </testcase>\n";
}

}  // namespace

std::string render_junit(const std::vector<FileReport>& reports, const ReportOptions& options) {
    const Severity fail_on = options.fail_on;
    std::size_t failures = 0, errors = 0;
    std::string cases;
    for (const FileReport& report : reports) {
        if (report.unreadable) ++errors;
        cases += testcase(report, fail_on, failures);
    }
    const std::string counts =
        fmt::format("tests=\"{}\" failures=\"{}\" errors=\"{}\"", reports.size(), failures, errors);
    return fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"armlint\" {0}>\n"
        "  <testsuite name=\"armlint\" {0} skipped=\"0\">\n{1}  </testsuite>\n</testsuites>\n",
        counts, cases);
}

}  // namespace armlint
