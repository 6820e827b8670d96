// The JSON reporter (`--format json`): one document, version 1. Keys are a contract: add new
// ones, never rename or remove.
#include <rapidjson/prettywriter.h>
#include <rapidjson/stringbuffer.h>

#include "armlint/report.hpp"

namespace armlint {

namespace {

using Writer = rapidjson::PrettyWriter<rapidjson::StringBuffer>;

void write_string(Writer& w, std::string_view key, std::string_view value) {
    w.Key(key.data(), static_cast<rapidjson::SizeType>(key.size()));
    const std::string text = valid_utf8(value);
    w.String(text.data(), static_cast<rapidjson::SizeType>(text.size()));
}

void write_uint(Writer& w, std::string_view key, std::uint64_t value) {
    w.Key(key.data(), static_cast<rapidjson::SizeType>(key.size()));
    w.Uint64(value);
}

// Positions like the diagnostic's own: 1-based, columns in characters, the end one past.
void write_fix(Writer& w, const Fix& fix) {
    w.Key("fix");
    w.StartObject();
    write_string(w, "applicability", applicability_name(fix.applicability));
    w.Key("edits");
    w.StartArray();
    for (const Edit& e : fix.edits) {
        w.StartObject();
        write_uint(w, "start_line", e.start.line);
        write_uint(w, "start_column", e.start.column);
        write_uint(w, "end_line", e.end.line);
        write_uint(w, "end_column", e.end.column);
        write_string(w, "content", e.content);
        w.EndObject();
    }
    w.EndArray();
    w.EndObject();
}

void write_diagnostic(Writer& w, const Diagnostic& d) {
    const Rule& rule = rule_info(d.rule);
    w.StartObject();
    write_string(w, "code", rule.code);
    write_string(w, "name", rule.name);
    write_string(w, "severity", severity_name(d.severity));
    write_uint(w, "line", d.location.start.line);
    write_uint(w, "column", d.location.start.column);
    write_uint(w, "end_line", d.location.end.line);
    write_uint(w, "end_column", d.location.end.column);
    write_string(w, "pointer", d.pointer);
    write_string(w, "message", d.message);
    write_string(w, "help", d.help);
    write_string(w, "note", d.note);
    if (d.stops_reading) {
        w.Key("stops_reading");
        w.Bool(true);
    }
    w.Key("related");
    w.StartArray();
    for (const Related& r : d.related) {
        w.StartObject();
        write_uint(w, "line", r.location.start.line);
        write_uint(w, "column", r.location.start.column);
        write_uint(w, "end_line", r.location.end.line);
        write_uint(w, "end_column", r.location.end.column);
        write_string(w, "message", r.message);
        if (!r.path.empty()) write_string(w, "path", r.path);
        w.EndObject();
    }
    w.EndArray();
    if (d.fix) write_fix(w, *d.fix);
    w.EndObject();
}

}  // namespace

std::string render_json(const std::vector<FileReport>& reports, const ReportOptions& options) {
    rapidjson::StringBuffer buffer;
    Writer w(buffer);
    w.SetIndent(' ', 2);
    w.StartObject();
    write_uint(w, "version", 1);
    w.Key("files");
    w.StartArray();
    for (const FileReport& report : reports) {
        w.StartObject();
        write_string(w, "path", report.path);
        if (report.unreadable) write_string(w, "error", report.read_error);
        w.Key("diagnostics");
        w.StartArray();
        for (const Diagnostic& d : report.diagnostics)
            write_diagnostic(w, d);
        w.EndArray();
        write_uint(w, "dropped", report.tally.not_shown);
        write_uint(w, "hidden", report.tally.hidden());
        w.Key("read_to_end");
        w.Bool(report.read_to_end);
        w.EndObject();
    }
    w.EndArray();
    const Summary s = summarize(reports, options.skipped);
    w.Key("summary");
    w.StartObject();
    write_uint(w, "files", s.files);
    write_uint(w, "errors", s.errors);
    write_uint(w, "warnings", s.warnings);
    write_uint(w, "infos", s.infos);
    write_uint(w, "files_with_diagnostics", s.files_with_diagnostics);
    write_uint(w, "unreadable", s.unreadable);
    write_uint(w, "skipped", s.skipped);
    write_uint(w, "hidden", s.hidden());
    w.EndObject();
    w.EndObject();
    std::string out(buffer.GetString(), buffer.GetSize());
    out += '\n';
    return out;
}

}  // namespace armlint
