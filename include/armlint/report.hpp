// Reporters turn located diagnostics into text for people or machines. They own no logic: every
// fact they print comes from the diagnostics and the rule table.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "armlint/utf8.hpp"

namespace armlint {

// What a format needs besides the reports. Paths are data here: the CLI finds them.
struct ReportOptions {
    bool color = false;
    bool quiet = false;         // text, concise: diagnostics only, no summary line
    bool explain_hints = true;  // text: `= see: armlint explain CODE`, once per code
    // text, concise: after the summary, how many of the shown diagnostics --fix would fix (off
    // in a run that fixes or prints the diff already).
    bool fix_hint = true;
    Severity fail_on = Severity::error;  // junit: diagnostics at or above it are failures
    // sarif, github: paths are made relative to the repository root (absolute, empty outside a
    // repository), the reports' relative paths being relative to the working directory.
    std::string repository_root;
    std::string working_directory;
    std::size_t skipped = 0;  // named files that are no animation file (summary line, JSON)
};

using Renderer = std::string (*)(const std::vector<FileReport>&, const ReportOptions&);

// The output formats of `armlint check --format`, in the order --help lists them.
struct OutputFormat {
    std::string_view name;
    std::string_view description;
    Renderer render;
    bool for_people;  // text and concise: --statistics is printed after them
};
std::span<const OutputFormat> output_formats();
const OutputFormat* find_output_format(std::string_view name);

// clang/rustc style: `path:line:col: severity[CODE]: message`, the source line with a caret,
// then `help:` and `note:` lines; a summary line at the end.
std::string render_text(const std::vector<FileReport>& reports, const ReportOptions& options);

// One JSON document:
// {"version":1,"files":[{"path","diagnostics":[{"code","severity","line","column","end_line",
//  "end_column","pointer","message","help","note", ...}],"dropped","hidden"}],"summary":{"files",
//  "errors","warnings","infos",...,"hidden"}}
std::string render_json(const std::vector<FileReport>& reports, const ReportOptions& options);

// One line per diagnostic: `path:line:col: severity[CODE]: message`, then the summary line.
std::string render_concise(const std::vector<FileReport>& reports, const ReportOptions& options);

// SARIF 2.1.0 for GitHub code scanning and other SARIF consumers: one run, every rule in
// tool.driver.rules, one result per diagnostic with a URI relative to %SRCROOT% (the
// repository root) and a region.
std::string render_sarif(const std::vector<FileReport>& reports, const ReportOptions& options);

// GitHub Actions workflow commands: `::error file=…,line=…,col=…,endLine=…,endColumn=…,
// title=CODE::message` (warning, notice), escaped as GitHub requires; paths relative to the
// repository root, which is what the runner resolves.
std::string render_github(const std::vector<FileReport>& reports, const ReportOptions& options);

// JUnit XML (GitLab, Jenkins): one testsuite, one testcase per file, a failure per diagnostic
// at or above `fail_on`; the others are listed in the testcase's system-out.
std::string render_junit(const std::vector<FileReport>& reports, const ReportOptions& options);

// `path` relative to `options.repository_root`; nullopt outside it or outside any repository.
std::optional<std::string> path_in_repository(const std::string& path,
                                              const ReportOptions& options);
// `path` as the repository sees it: relative to its root when inside it, else unchanged.
std::string repository_path(const std::string& path, const ReportOptions& options);

// Counts per rule, most frequent first: `  12  C303  empty-clip`.
std::string render_statistics(const std::vector<FileReport>& reports);

// "102 more not shown: 102 warnings (at most 1000 ...)" for a file whose cap was reached;
// empty when every diagnostic of the file is shown. Every format prints it in its own way.
std::string not_shown_line(const FileReport& report);

// "cannot read the file: <why>" (or "the folder") for an unreadable report.
std::string unreadable_message(const FileReport& report);

// The summary line of the text format: `3 errors, 1 warning in 2 of 7 files`.
std::string summary_line(const Summary& summary);
// `fixable: 3 with --fix, 1 more with --fix --unsafe-fixes`, counting the shown diagnostics of
// files --fix may rewrite (not archive members); empty when none has a fix.
std::string fixable_line(const std::vector<FileReport>& reports);

// `A715: 17 references to mod:block/x, which has no model`: one line per rule and cause
// (Diagnostic::cause) shared by two or more diagnostics, in first-seen order; empty if none.
std::string cause_lines(const std::vector<FileReport>& reports);

}  // namespace armlint
