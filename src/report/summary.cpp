#include <fmt/format.h>

#include <algorithm>

#include "armlint/plural.hpp"
#include "armlint/report.hpp"

namespace armlint {

Summary summarize(const std::vector<FileReport>& reports, std::size_t skipped) {
    Summary s;
    s.skipped = skipped;
    for (const FileReport& r : reports) {
        ++s.files;
        if (r.unreadable) ++s.unreadable;
        if (r.tally.total() > 0) ++s.files_with_diagnostics;
        const Tally& t = r.tally;
        const std::size_t shown = t.errors +
                                  (t.lowest_shown <= Severity::warning ? t.warnings : 0) +
                                  (t.lowest_shown <= Severity::info ? t.infos : 0);
        if (shown > 0 || r.unreadable) ++s.files_with_shown;
        s.errors += r.tally.errors;
        s.warnings += r.tally.warnings;
        s.infos += r.tally.infos;
        s.lowest_shown = std::max(s.lowest_shown, r.tally.lowest_shown);
    }
    return s;
}

std::size_t Summary::hidden() const {
    return (lowest_shown > Severity::info ? infos : 0) +
           (lowest_shown > Severity::warning ? warnings : 0);
}

namespace {
std::string count(std::size_t n, std::string_view word) {
    return counted(n, word);
}
}  // namespace

std::string not_shown_line(const FileReport& report) {
    const Tally& t = report.tally;
    if (t.not_shown == 0) return {};
    std::size_t shown[3] = {0, 0, 0};
    for (const Diagnostic& d : report.diagnostics)
        ++shown[static_cast<int>(d.severity)];
    std::string parts;
    for (Severity s : {Severity::error, Severity::warning, Severity::info}) {
        if (s < t.lowest_shown) continue;  // --severity, not the cap
        const std::size_t hidden = t.of(s) - std::min(t.of(s), shown[static_cast<int>(s)]);
        if (hidden == 0) continue;
        if (!parts.empty()) parts += ", ";
        parts += count(hidden, severity_name(s));
    }
    return fmt::format(
        "{} more not shown: {} (at most {} warnings and infos are shown per file; "
        "every count includes them)",
        t.not_shown, parts, t.cap);
}

// `1 error, 20 warnings (65 infos hidden: --severity info)`: the shown severities, then the
// hidden ones with the --severity that shows them all.
std::string summary_line(const Summary& s) {
    std::string line = count(s.errors, "error");
    std::string hidden;
    Severity lowest_hidden = Severity::error;
    for (Severity severity : {Severity::warning, Severity::info}) {
        const std::size_t n = severity == Severity::warning ? s.warnings : s.infos;
        const std::string counted = count(n, severity_name(severity));
        if (severity >= s.lowest_shown) {
            if (n > 0 || severity == Severity::warning) line += ", " + counted;
        } else if (n > 0) {
            hidden += (hidden.empty() ? "" : ", ") + counted;
            lowest_hidden = severity;
        }
    }
    if (!hidden.empty()) {
        line += fmt::format(" ({} hidden: --severity {})", hidden, severity_name(lowest_hidden));
    }
    line += fmt::format(" in {} of {}", s.files_with_shown, count(s.files, "file"));
    if (s.unreadable > 0) line += fmt::format(" ({} could not be read)", s.unreadable);
    if (s.skipped > 0) {
        line += fmt::format("; {} skipped (no armature, ASM or model)", count(s.skipped, "file"));
    }
    return line;
}

std::string unreadable_message(const FileReport& report) {
    return fmt::format("cannot read the {}: {}", report.unreadable_folder ? "folder" : "file",
                       report.read_error);
}

std::string cause_lines(const std::vector<FileReport>& reports) {
    struct Group {
        RuleId rule;
        std::string cause;
        std::size_t count;
    };
    std::vector<Group> groups;  // first-seen order
    for (const FileReport& report : reports) {
        for (const Diagnostic& d : report.diagnostics) {
            if (d.cause.empty()) continue;
            auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
                return g.rule == d.rule && g.cause == d.cause;
            });
            if (it == groups.end()) {
                groups.push_back({d.rule, d.cause, 1});
            } else {
                ++it->count;
            }
        }
    }
    std::string out;
    for (const Group& g : groups) {
        if (g.count < 2) continue;
        out += fmt::format("{}: {} references to {}\n", rule_info(g.rule).code, g.count, g.cause);
    }
    return out;
}

std::string fixable_line(const std::vector<FileReport>& reports) {
    std::size_t safe = 0, unsafe = 0;
    for (const FileReport& report : reports) {
        if (report.unreadable || report.origin == FileReport::Origin::archive_member) continue;
        for (const Diagnostic& d : report.diagnostics) {
            if (!d.fix) continue;
            ++(d.fix->applicability == Applicability::safe ? safe : unsafe);
        }
    }
    if (safe == 0 && unsafe == 0) return {};
    if (safe == 0) return fmt::format("fixable: {} with --fix --unsafe-fixes", unsafe);
    std::string line = fmt::format("fixable: {} with --fix", safe);
    if (unsafe > 0) line += fmt::format(", {} more with --fix --unsafe-fixes", unsafe);
    return line;
}

}  // namespace armlint
