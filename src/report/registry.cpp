// The one list of `armlint check` output formats: --format's accepted values, its help and the
// dispatch all read it.
#include <algorithm>

#include "armlint/report.hpp"

namespace armlint {

namespace {
constexpr OutputFormat kFormats[] = {
    {"text", "for people: the source line, a caret, help and the Forge note", render_text, true},
    {"concise", "one path:line:col: severity[CODE]: message line per diagnostic", render_concise,
     true},
    {"json", "one JSON document (version 1)", render_json, false},
    {"sarif", "SARIF 2.1.0, for GitHub code scanning", render_sarif, false},
    {"github", "GitHub Actions annotations", render_github, false},
    {"junit", "JUnit XML, for GitLab and Jenkins", render_junit, false},
};
}  // namespace

std::span<const OutputFormat> output_formats() {
    return kFormats;
}

const OutputFormat* find_output_format(std::string_view name) {
    const auto it = std::find_if(std::begin(kFormats), std::end(kFormats),
                                 [&](const OutputFormat& f) { return f.name == name; });
    return it == std::end(kFormats) ? nullptr : it;
}

}  // namespace armlint
