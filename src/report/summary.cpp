#include <fmt/format.h>

#include "armlint/report.hpp"

namespace armlint {

Summary summarize(const std::vector<FileReport>& reports) {
    Summary s;
    for (const FileReport& r : reports) {
        ++s.files;
        if (r.unreadable) ++s.unreadable;
        if (!r.diagnostics.empty()) ++s.files_with_diagnostics;
        for (const Diagnostic& d : r.diagnostics) {
            if (d.severity == Severity::error) ++s.errors;
            if (d.severity == Severity::warning) ++s.warnings;
            if (d.severity == Severity::info) ++s.infos;
        }
    }
    return s;
}

namespace {
std::string count(std::size_t n, std::string_view word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}
}  // namespace

std::string summary_line(const Summary& s) {
    std::string line = count(s.errors, "error") + ", " + count(s.warnings, "warning");
    if (s.infos > 0) line += ", " + count(s.infos, "info");
    line += fmt::format(" in {} of {}", s.files_with_diagnostics, count(s.files, "file"));
    if (s.unreadable > 0) line += fmt::format(" ({} could not be read)", s.unreadable);
    return line;
}

}  // namespace armlint
