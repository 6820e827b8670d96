#include "invariants.hpp"

#include <rapidjson/document.h>
#include <rapidjson/error/en.h>

#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "armlint/report.hpp"
#include "armlint/utf8.hpp"

namespace armlint::fuzz {

namespace {

auto span_key(const Span& s) {
    return std::tie(s.begin, s.end, s.start, s.file);
}

bool same_related(const Related& a, const Related& b) {
    return span_key(a.span) == span_key(b.span) && a.message == b.message;
}

bool same_diagnostic(const Diagnostic& a, const Diagnostic& b) {
    if (std::tie(a.rule, a.severity, a.pointer, a.message, a.help, a.note, a.discarded) !=
            std::tie(b.rule, b.severity, b.pointer, b.message, b.help, b.note, b.discarded) ||
        span_key(a.span) != span_key(b.span) || a.related.size() != b.related.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.related.size(); ++i) {
        if (!same_related(a.related[i], b.related[i])) return false;
    }
    return true;
}

// The line:column of `offset`, counted the way the README says: 1-based, a UTF-8 character
// (not a byte) per column, a leading BOM not counted.
Position counted_position(std::string_view bytes, std::size_t offset) {
    std::size_t i = bytes.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    Position at{1, 1};
    for (; i < offset && i < bytes.size(); ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c == '\n') {
            ++at.line;
            at.column = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++at.column;
        }
    }
    return at;
}

bool same_position(Position a, Position b) {
    return a.line == b.line && a.column == b.column;
}

void require_span(std::string_view bytes, const Span& span, const Location& location,
                  std::string_view what) {
    require(span.start == SpanStart::exact, std::string(what) + ": span not resolved");
    require(span.begin <= span.end, std::string(what) + ": span ends before it begins");
    require(span.end <= bytes.size(), std::string(what) + ": span ends after the file");
    require(same_position(location.start, counted_position(bytes, span.begin)),
            std::string(what) + ": start line:column is not the span's");
    require(same_position(location.end, counted_position(bytes, span.end)),
            std::string(what) + ": end line:column is not the span's");
}

void require_json(const std::string& text, std::string_view format) {
    rapidjson::Document document;
    document.Parse<rapidjson::kParseValidateEncodingFlag>(text.c_str(), text.size());
    if (document.HasParseError()) {
        std::fprintf(stderr, "%.*s output at byte %zu: %s\n%s\n", static_cast<int>(format.size()),
                     format.data(), document.GetErrorOffset(),
                     rapidjson::GetParseError_En(document.GetParseError()), text.c_str());
    }
    require(!document.HasParseError(), "the JSON format is not valid JSON");
}

}  // namespace

void require(bool ok, std::string_view what) {
    if (ok) return;
    std::fprintf(stderr, "armlint fuzz invariant failed: %.*s\n", static_cast<int>(what.size()),
                 what.data());
    std::abort();
}

bool same_diagnostics(const std::vector<Diagnostic>& a, const std::vector<Diagnostic>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!same_diagnostic(a[i], b[i])) return false;
    }
    return true;
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics) {
        out += std::string(rule_info(d.rule).code) + " [" + std::to_string(d.span.begin) + ", " +
               std::to_string(d.span.end) + ") " + d.pointer + ": " + d.message + "\n";
    }
    return out;
}

bool same_tally(const Tally& a, const Tally& b) {
    return std::tie(a.errors, a.warnings, a.infos, a.not_shown) ==
           std::tie(b.errors, b.warnings, b.infos, b.not_shown);
}

void require_located(std::string_view bytes, const std::vector<Diagnostic>& diagnostics) {
    for (const Diagnostic& d : diagnostics) {
        require_span(bytes, d.span, d.location, rule_info(d.rule).code);
        for (const Related& r : d.related) {
            if (r.span.file == kThisFile) require_span(bytes, r.span, r.location, "related");
        }
    }
}

void require_renderable(const std::vector<FileReport>& reports) {
    for (const OutputFormat& format : output_formats()) {
        for (bool color : {false, true}) {
            if (color && !format.for_people) continue;  // only text and concise have colour
            ReportOptions options;
            options.color = color;
            const std::string text = format.render(reports, options);
            require(is_valid_utf8(text), std::string(format.name) + " output is not UTF-8");
            if (format.name == "json" || format.name == "sarif") require_json(text, format.name);
        }
    }
}

}  // namespace armlint::fuzz
