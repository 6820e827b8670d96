#include "cli/fix_files.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "armlint/plural.hpp"
#include "armlint/utf8.hpp"
#include "fix/replace_file.hpp"
#include "fix/unified_diff.hpp"

namespace armlint::cli {

namespace {

void count(const FileReport& report, FixResults& results) {
    results.fixed += report.fixed.size();
    for (RuleId rule : report.fixed)
        ++results.by_rule[rule];
    ++results.files_changed;
}

}  // namespace

FixResults settle_fixes(const std::vector<FileReport>& reports, bool written) {
    FixResults results;
    for (const FileReport& report : reports) {
        if (report.origin == FileReport::Origin::standard_input && report.fixed_text) {
            results.standard_input = *report.fixed_text;
        }
        if (!report.fixed_text || !report.original_text ||
            *report.fixed_text == *report.original_text) {
            continue;
        }
        if (report.origin == FileReport::Origin::archive_member) {
            std::fprintf(stderr,
                         "armlint: note: %s is in an archive: not modified (%s available; "
                         "extract it to fix it)\n",
                         printable(report.path).c_str(),
                         counted(report.fixed.size(), "fix", "fixes").c_str());
            continue;
        }
        if (!written) {
            results.diff +=
                fix::unified_diff(*report.original_text, *report.fixed_text, report.path);
            count(report, results);
            continue;
        }
        if (!report.fix_applied) {
            std::fprintf(stderr, "armlint: cannot fix %s: %s (the file is unchanged)\n",
                         printable(report.path).c_str(), report.fix_error.c_str());
            results.write_failed = true;
            continue;
        }
        count(report, results);
    }
    return results;
}

fix::ReplaceOptions replace_options() {
    return {.fail_rename = std::getenv("ARMLINT_TEST_FAIL_RENAME") != nullptr};
}

bool write_fixed_file(const std::string& path, const std::string& text, std::string& error) {
    return fix::replace_file(path, text, error, replace_options());
}

std::string fixed_line(const FixResults& results, bool would) {
    std::string line = fmt::format("{}: {}", would ? "would fix" : "fixed", results.fixed);
    std::string parts;
    for (const auto& [rule, n] : results.by_rule)
        parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", n, rule_info(rule).name);
    if (!parts.empty()) line += " (" + parts + ")";
    return line + "\n";
}

}  // namespace armlint::cli
