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

// The summary line of the text format: `3 errors, 1 warning in 2 of 7 files`.
std::string summary_line(const Summary& summary);

}  // namespace armlint
