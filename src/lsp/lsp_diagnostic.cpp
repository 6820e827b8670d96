#include "lsp/lsp_diagnostic.hpp"

#include <filesystem>

#include "lsp/uri.hpp"

namespace armlint::lsp {

namespace {

int lsp_severity(Severity s) {
    switch (s) {
        case Severity::error:
            return 1;
        case Severity::warning:
            return 2;
        case Severity::info:
            return 3;
    }
    return 1;
}

// Names and joints that nothing reaches: editors fade them out.
bool is_unnecessary(RuleId rule) {
    return rule == RuleId::unreachable_identity_name || rule == RuleId::unused_joint;
}

void write_related(JsonWriter& w, const Related& r, const std::string& uri, const IndexedText& own,
                   FileTexts& texts) {
    std::string where = uri;
    LspPosition start, end;
    if (r.span.file == kThisFile) {
        start = own.index.position(r.span.begin);
        end = own.index.position(r.span.end);
    } else {
        // Other files are named as the CLI shows them (relative to the working folder).
        std::error_code ec;
        const std::string path =
            std::filesystem::absolute(r.path, ec).lexically_normal().generic_string();
        where = uri_of_path(path);
        if (r.span.file != kNoFile && r.location.start.line > 0) {
            if (const IndexedText* other = texts.of(path)) {
                start = other->index.position(r.span.begin);
                end = other->index.position(r.span.end);
            }
        }
    }
    w.StartObject();
    w.Key("location");
    w.StartObject();
    w.Key("uri");
    write_string(w, where);
    w.Key("range");
    write_range(w, start, end);
    w.EndObject();
    w.Key("message");
    write_string(w, r.message);
    w.EndObject();
}

}  // namespace

std::string rule_href(RuleId rule) {
    return "https://armlint.dev/rules/" + std::string(rule_info(rule).code);
}

void write_diagnostic(JsonWriter& w, const Diagnostic& d, const std::string& uri,
                      const IndexedText& own, FileTexts& texts) {
    const Rule& rule = rule_info(d.rule);
    w.StartObject();
    w.Key("range");
    write_range(w, own.index.position(d.span.begin), own.index.position(d.span.end));
    w.Key("severity");
    w.Int(lsp_severity(d.severity));
    w.Key("code");
    write_string(w, rule.code);
    w.Key("codeDescription");
    w.StartObject();
    w.Key("href");
    write_string(w, rule_href(d.rule));
    w.EndObject();
    w.Key("source");
    w.String("armlint");
    w.Key("message");
    std::string message = d.message;
    if (!d.help.empty()) message += "\nhelp: " + d.help;
    if (d.stops_reading) message += "\n" + std::string(kStopsReadingNote);
    write_string(w, message);
    if (is_unnecessary(d.rule)) {
        w.Key("tags");
        w.StartArray();
        w.Int(1);
        w.EndArray();
    }
    if (!d.related.empty()) {
        w.Key("relatedInformation");
        w.StartArray();
        for (const Related& r : d.related)
            write_related(w, r, uri, own, texts);
        w.EndArray();
    }
    w.EndObject();
}

void write_unreadable(JsonWriter& w, std::string_view message) {
    w.StartObject();
    w.Key("range");
    write_range(w, {}, {});
    w.Key("severity");
    w.Int(1);
    w.Key("source");
    w.String("armlint");
    w.Key("message");
    write_string(w, message);
    w.EndObject();
}

}  // namespace armlint::lsp
