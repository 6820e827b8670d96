// The text reporter: what a person reads in a terminal, an editor's build log or CI.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <set>

#include "armlint/report.hpp"
#include "report/palette.hpp"

namespace armlint {

namespace {

bool is_continuation(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The caret line under the excerpt: the same whitespace as the source (tabs stay tabs so the
// caret lines up), then one '^' per character of the token on this line.
std::string caret_line(const Location& loc) {
    std::string out;
    std::uint32_t column = loc.text_column;
    std::size_t i = 0;
    for (; i < loc.line_text.size() && column < loc.start.column; ++i) {
        const char c = loc.line_text[i];
        if (is_continuation(c)) continue;
        out.push_back(c == '\t' ? '\t' : ' ');
        ++column;
    }
    std::uint32_t width = 1;
    if (loc.end.line == loc.start.line && loc.end.column > loc.start.column) {
        width = loc.end.column - loc.start.column;
    } else if (loc.end.line != loc.start.line) {
        std::uint32_t rest = 0;
        for (; i < loc.line_text.size(); ++i)
            rest += is_continuation(loc.line_text[i]) ? 0 : 1;
        width = std::max<std::uint32_t>(1, rest);
    }
    out.append(std::min<std::uint32_t>(width, 200), '^');
    return out;
}

// `explained`: the codes whose `= see:` line was printed already (once per code per run).
// `text` itself when it is valid UTF-8 (nearly always), else valid_utf8's copy in `storage`.
std::string_view utf8_view(std::string_view text, std::string& storage) {
    if (is_valid_utf8(text)) return text;
    storage = valid_utf8(text);
    return storage;
}

void render_diagnostic(std::string& out, const std::string& path, const Diagnostic& d,
                       const Palette& p, std::set<RuleId>* explained) {
    auto to = std::back_inserter(out);  // each line formatted into `out`, no temporary
    std::string storage;
    const Rule& rule = rule_info(d.rule);
    const Location& loc = d.location;
    const std::string_view color = p.of(d.severity);
    fmt::format_to(to, "{}{}:{}:{}:{} {}{}[{}]{}: {}{}{}\n", p.bold, path, loc.start.line,
                   loc.start.column, p.reset, color, severity_name(d.severity), rule.code, p.reset,
                   p.bold, utf8_view(d.message, storage), p.reset);
    const std::string gutter(std::to_string(loc.start.line).size(), ' ');
    if (!loc.line_text.empty()) {
        fmt::format_to(to, "{}{} |{}\n", p.blue, gutter, p.reset);
        fmt::format_to(to, "{}{} |{} {}\n", p.blue, loc.start.line, p.reset,
                       printable_excerpt(loc.line_text));
        fmt::format_to(to, "{}{} |{} {}{}{} {}\n", p.blue, gutter, p.reset, color, caret_line(loc),
                       p.reset, rule.name);
    }
    for (const Related& r : d.related) {
        if (r.path.empty()) {
            fmt::format_to(to, "{}{} = {}{}:{}:{}: {}\n", p.blue, gutter, p.reset, path,
                           r.location.start.line, r.location.start.column, r.message);
            continue;
        }
        // A place in another file: its own excerpt, under its path. A file that does not
        // exist has its path alone.
        const Location& at = r.location;
        if (at.start.line == 0) {
            fmt::format_to(to, "{}{}::: {}{}\n{}{} = {}{}\n", p.blue, gutter, p.reset, r.path,
                           p.blue, gutter, p.reset, r.message);
            continue;
        }
        const std::string line_number = std::to_string(at.start.line);
        const std::string pad(std::max(gutter.size(), line_number.size()), ' ');
        fmt::format_to(to, "{}{}::: {}{}:{}:{}\n", p.blue, pad, p.reset, r.path, at.start.line,
                       at.start.column);
        if (at.line_text.empty()) {
            fmt::format_to(to, "{}{} = {}{}\n", p.blue, pad, p.reset, r.message);
            continue;
        }
        fmt::format_to(to, "{}{} |{}\n", p.blue, pad, p.reset);
        fmt::format_to(to, "{}{:>{}} |{} {}\n", p.blue, line_number, pad.size(), p.reset,
                       printable_excerpt(at.line_text));
        fmt::format_to(to, "{}{} |{} {}{}{} {}\n", p.blue, pad, p.reset, p.blue, caret_line(at),
                       p.reset, r.message);
    }
    if (!d.help.empty()) {
        fmt::format_to(to, "{}{} = {}help{}: {}\n", p.blue, gutter, p.bold, p.reset,
                       utf8_view(d.help, storage));
    }
    if (!d.note.empty()) {
        fmt::format_to(to, "{}{} = {}note{}: {}\n", p.blue, gutter, p.bold, p.reset, d.note);
    }
    if (explained != nullptr && explained->insert(d.rule).second) {
        fmt::format_to(to, "{}{} = {}see{}: armlint explain {}\n", p.blue, gutter, p.bold, p.reset,
                       rule.code);
    }
    out += '\n';
}

}  // namespace

std::string render_text(const std::vector<FileReport>& reports, const ReportOptions& options) {
    const Palette& p = palette(options.color);
    std::set<RuleId> explained;
    std::set<RuleId>* hints = options.explain_hints ? &explained : nullptr;
    std::string out;
    for (const FileReport& report : reports) {
        if (report.unreadable) {
            out += fmt::format("{}{}:{} {}error{}: {}\n\n", p.bold, report.path, p.reset, p.red,
                               p.reset, unreadable_message(report));
            continue;
        }
        for (const Diagnostic& d : report.diagnostics)
            render_diagnostic(out, report.path, d, p, hints);
        if (const std::string line = not_shown_line(report); !line.empty()) {
            out += fmt::format("{}{}:{} {}\n\n", p.bold, report.path, p.reset, line);
        }
    }
    if (!options.quiet) {
        out += cause_lines(reports);
        out += summary_line(summarize(reports, options.skipped)) + "\n";
        if (const std::string line = fixable_line(reports); options.fix_hint && !line.empty()) {
            out += line + "\n";
        }
    }
    return out;
}

}  // namespace armlint
