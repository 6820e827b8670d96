// `--format github`: GitHub Actions workflow commands, which the runner turns into annotations
// on the pull request.
#include <fmt/format.h>

#include "armlint/report.hpp"

namespace armlint {

namespace {

// The message part of a workflow command: GitHub decodes %25, %0D and %0A.
std::string escape_data(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '%') {
            out += "%25";
        } else if (c == '\r') {
            out += "%0D";
        } else if (c == '\n') {
            out += "%0A";
        } else {
            out += c;
        }
    }
    return out;
}

// A property value (file, title): also ':' and ',' which separate properties.
std::string escape_property(std::string_view text) {
    std::string out;
    for (char c : escape_data(text)) {
        if (c == ':') {
            out += "%3A";
        } else if (c == ',') {
            out += "%2C";
        } else {
            out += c;
        }
    }
    return out;
}

std::string_view command(Severity s) {
    return s == Severity::error ? "error" : s == Severity::warning ? "warning" : "notice";
}

}  // namespace

std::string render_github(const std::vector<FileReport>& reports, const ReportOptions& options) {
    std::string out;
    for (const FileReport& report : reports) {
        const std::string file = escape_property(repository_path(report.path, options));
        if (report.unreadable) {
            out += fmt::format("::error file={},title=armlint::{}\n", file,
                               escape_data(unreadable_message(report)));
        }
        for (const Diagnostic& d : report.diagnostics) {
            const Location& at = d.location;
            std::string message = valid_utf8(d.message);
            if (!d.help.empty()) message += "\nhelp: " + valid_utf8(d.help);
            if (d.stops_reading) message += fmt::format("\nnote: {}", kStopsReadingNote);
            out += fmt::format("::{} file={},line={},col={},endLine={},endColumn={},title={}::{}\n",
                               command(d.severity), file, at.start.line, at.start.column,
                               at.end.line, at.end.column, escape_property(rule_info(d.rule).code),
                               escape_data(message));
        }
        if (const std::string line = not_shown_line(report); !line.empty()) {
            out += fmt::format("::notice file={},title=armlint::{}\n", file, escape_data(line));
        }
    }
    return out;
}

}  // namespace armlint
