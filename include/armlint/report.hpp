// Reporters turn located diagnostics into text for people or machines. They own no logic: every
// fact they print comes from the diagnostics and the rule table.
#pragma once

#include <string>
#include <vector>

#include "armlint/diagnostic.hpp"
#include "armlint/utf8.hpp"

namespace armlint {

struct TextOptions {
    bool color = false;
    bool quiet = false;  // diagnostics only: no summary line
};

// clang/rustc style: `path:line:col: severity[CODE]: message`, the source line with a caret,
// then `help:` and `note:` lines; a summary line at the end.
std::string render_text(const std::vector<FileReport>& reports, const TextOptions& options);

// One JSON document:
// {"version":1,"files":[{"path","diagnostics":[{"code","severity","line","column","end_line",
//  "end_column","pointer","message","help","note", ...}]}],"summary":{"files","errors",
//  "warnings","infos"}}
std::string render_json(const std::vector<FileReport>& reports);

// One line per diagnostic: `path:line:col: severity[CODE]: message`, then the summary line.
std::string render_concise(const std::vector<FileReport>& reports, bool quiet);

// SARIF 2.1.0 for GitHub code scanning and other SARIF consumers: one run, every rule in
// tool.driver.rules, one result per diagnostic with a relative URI and a region.
std::string render_sarif(const std::vector<FileReport>& reports);

// GitHub Actions workflow commands: `::error file=…,line=…,col=…,endLine=…,endColumn=…,
// title=CODE::message` (warning, notice), escaped as GitHub requires.
std::string render_github(const std::vector<FileReport>& reports);

// JUnit XML (GitLab, Jenkins): one testsuite, one testcase per file, a failure per diagnostic
// at or above `fail_on`; the others are listed in the testcase's system-out.
std::string render_junit(const std::vector<FileReport>& reports, Severity fail_on);

// Counts per rule, most frequent first: `  12  C303  empty-clip`.
std::string render_statistics(const std::vector<FileReport>& reports);

// "102 more not shown: 102 warnings (at most 1000 ...)" for a file whose cap was reached;
// empty when every diagnostic of the file is shown. Every format prints it in its own way.
std::string not_shown_line(const FileReport& report);

// The summary line of the text format: `3 errors, 1 warning in 2 of 7 files`.
std::string summary_line(const Summary& summary);

}  // namespace armlint
