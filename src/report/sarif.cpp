// `--format sarif`: SARIF 2.1.0, as GitHub code scanning accepts it.
#include <fmt/format.h>
#include <rapidjson/prettywriter.h>
#include <rapidjson/stringbuffer.h>

#include <filesystem>

#include "armlint/report.hpp"
#include "armlint/version.hpp"

namespace armlint {

namespace {

using Writer = rapidjson::PrettyWriter<rapidjson::StringBuffer>;

constexpr std::string_view kInformationUri = "https://armlint.dev";
// The base of every artifact URI inside the repository (SARIF 2.1.0, 3.14.14).
constexpr std::string_view kSourceRoot = "%SRCROOT%";

void key(Writer& w, std::string_view k) {
    w.Key(k.data(), static_cast<rapidjson::SizeType>(k.size()));
}

void string(Writer& w, std::string_view k, std::string_view value) {
    key(w, k);
    const std::string text = valid_utf8(value);
    w.String(text.data(), static_cast<rapidjson::SizeType>(text.size()));
}

void text_object(Writer& w, std::string_view k, std::string_view text) {
    key(w, k);
    w.StartObject();
    string(w, "text", text);
    w.EndObject();
}

std::string_view level(Severity s) {
    return s == Severity::error ? "error" : s == Severity::warning ? "warning" : "note";
}

// A relative reference (RFC 3986) for a path as the user named it; absolute paths become
// file:// URIs.
std::string path_uri(std::string_view path) {
    std::string out = path.starts_with('/') ? "file://" : "";
    for (unsigned char c : path) {
        const bool plain =
            std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~';
        out += plain ? std::string(1, static_cast<char>(c)) : fmt::format("%{:02X}", c);
    }
    return out;
}

// Stable across edits that move a problem to another line: rule, file, pointer and message.
std::string fingerprint(const std::string& path, const Diagnostic& d) {
    std::uint64_t hash = 1469598103934665603ull;
    for (std::string_view part : {rule_info(d.rule).code, std::string_view(path),
                                  std::string_view(d.pointer), std::string_view(d.message)}) {
        for (unsigned char c : part)
            hash = (hash ^ c) * 1099511628211ull;
        hash = (hash ^ 0xFF) * 1099511628211ull;
    }
    return fmt::format("{:016x}", hash);
}

void write_rule(Writer& w, const Rule& r) {
    w.StartObject();
    string(w, "id", r.code);
    string(w, "name", r.name);
    text_object(w, "shortDescription", r.summary);
    text_object(w, "fullDescription", r.description);
    key(w, "help");
    w.StartObject();
    string(w, "text", fmt::format("{} What Forge does: {}", r.fix, r.forge));
    string(w, "markdown",
           fmt::format("{}\n\n**What Forge does:** {}\n\n**Bad:** `{}`\n\n"
                       "**Good:** `{}`",
                       r.fix, r.forge, r.bad, r.good));
    w.EndObject();
    key(w, "defaultConfiguration");
    w.StartObject();
    string(w, "level", level(r.severity));
    w.EndObject();
    w.EndObject();
}

void write_region(Writer& w, const Location& at) {
    key(w, "region");
    w.StartObject();
    key(w, "startLine");
    w.Uint(at.start.line);
    key(w, "startColumn");
    w.Uint(at.start.column);
    key(w, "endLine");
    w.Uint(std::max(at.end.line, at.start.line));
    key(w, "endColumn");
    w.Uint(at.end.line > at.start.line ? at.end.column : std::max(at.end.column, at.start.column));
    w.EndObject();
}

// Where a report's file is: relative to %SRCROOT% inside the repository; elsewhere relative to
// the working directory as the user named it, or an absolute file:// URI.
struct Artifact {
    std::string path;
    bool from_root = false;
};

Artifact artifact(const std::string& path, const ReportOptions& options) {
    if (auto in_repository = path_in_repository(path, options)) return {*in_repository, true};
    if (options.repository_root.empty() || path.starts_with('/')) return {path, false};
    return {(std::filesystem::path(options.working_directory) / path).lexically_normal().string(),
            false};
}

void write_physical_location(Writer& w, const Artifact& file, const Location& at) {
    key(w, "physicalLocation");
    w.StartObject();
    key(w, "artifactLocation");
    w.StartObject();
    string(w, "uri", path_uri(file.path));
    if (file.from_root) string(w, "uriBaseId", kSourceRoot);
    w.EndObject();
    if (at.start.line > 0) write_region(w, at);
    w.EndObject();
}

// SARIF 2.1.0, 3.55: one fix, its edits as replacements of regions of the result's file (an
// empty region inserts).
void write_fix(Writer& w, const Artifact& file, const Fix& fix) {
    key(w, "fixes");
    w.StartArray();
    w.StartObject();
    text_object(w, "description",
                fix.applicability == Applicability::safe ? "safe fix" : "unsafe fix");
    key(w, "artifactChanges");
    w.StartArray();
    w.StartObject();
    key(w, "artifactLocation");
    w.StartObject();
    string(w, "uri", path_uri(file.path));
    if (file.from_root) string(w, "uriBaseId", kSourceRoot);
    w.EndObject();
    key(w, "replacements");
    w.StartArray();
    for (const Edit& e : fix.edits) {
        w.StartObject();
        key(w, "deletedRegion");
        w.StartObject();
        key(w, "startLine");
        w.Uint(e.start.line);
        key(w, "startColumn");
        w.Uint(e.start.column);
        key(w, "endLine");
        w.Uint(e.end.line);
        key(w, "endColumn");
        w.Uint(e.end.column);
        w.EndObject();
        key(w, "insertedContent");
        w.StartObject();
        string(w, "text", e.content);
        w.EndObject();
        w.EndObject();
    }
    w.EndArray();
    w.EndObject();
    w.EndArray();
    w.EndObject();
    w.EndArray();
}

void write_result(Writer& w, const Artifact& file, const Diagnostic& d,
                  const ReportOptions& options) {
    const Rule& r = rule_info(d.rule);
    w.StartObject();
    string(w, "ruleId", r.code);
    key(w, "ruleIndex");
    w.Uint(static_cast<unsigned>(d.rule));
    string(w, "level", level(d.severity));
    std::string message = d.message;
    if (!d.help.empty()) message += fmt::format(" (help: {})", d.help);
    if (d.stops_reading) message += fmt::format(" {}", kStopsReadingNote);
    text_object(w, "message", message);
    key(w, "locations");
    w.StartArray();
    w.StartObject();
    write_physical_location(w, file, d.location);
    if (!d.pointer.empty()) {
        // The value at fault as a JSON pointer (RFC 6901), as in the JSON format.
        key(w, "logicalLocations");
        w.StartArray();
        w.StartObject();
        string(w, "fullyQualifiedName", d.pointer);
        string(w, "kind", "value");
        w.EndObject();
        w.EndArray();
    }
    w.EndObject();
    w.EndArray();
    if (!d.related.empty()) {
        key(w, "relatedLocations");
        w.StartArray();
        for (std::size_t i = 0; i < d.related.size(); ++i) {
            const Related& rel = d.related[i];
            w.StartObject();
            key(w, "id");
            w.Uint(static_cast<unsigned>(i + 1));
            write_physical_location(w, rel.path.empty() ? file : artifact(rel.path, options),
                                    rel.location);
            text_object(w, "message", rel.message);
            w.EndObject();
        }
        w.EndArray();
    }
    if (d.fix) write_fix(w, file, *d.fix);
    key(w, "partialFingerprints");
    w.StartObject();
    string(w, "armlint/v1", fingerprint(file.path, d));
    w.EndObject();
    w.EndObject();
}

void write_invocation(Writer& w, const std::vector<FileReport>& reports) {
    key(w, "invocations");
    w.StartArray();
    w.StartObject();
    bool ok = true;
    key(w, "toolExecutionNotifications");
    w.StartArray();
    for (const FileReport& report : reports) {
        if (const std::string line = not_shown_line(report); !line.empty()) {
            w.StartObject();
            string(w, "level", "warning");
            text_object(w, "message", report.path + ": " + line);
            w.EndObject();
        }
        if (!report.unreadable && !report.read_to_end) {
            w.StartObject();
            string(w, "level", "warning");
            text_object(w, "message",
                        report.path +
                            ": armlint could not read the file to its end; the rest of the file "
                            "is not checked");
            w.EndObject();
        }
        if (!report.unreadable) continue;
        ok = false;
        w.StartObject();
        string(w, "level", "error");
        text_object(w, "message", report.path + ": " + unreadable_message(report));
        w.EndObject();
    }
    w.EndArray();
    key(w, "executionSuccessful");
    w.Bool(ok);
    w.EndObject();
    w.EndArray();
}

// %SRCROOT% is the repository root, as an absolute file:// URI ending in '/'.
void write_base_ids(Writer& w, const ReportOptions& options) {
    if (options.repository_root.empty()) return;
    std::string root = options.repository_root;
    if (!root.ends_with('/')) root += '/';
    key(w, "originalUriBaseIds");
    w.StartObject();
    key(w, kSourceRoot);
    w.StartObject();
    string(w, "uri", path_uri(root));
    w.EndObject();
    w.EndObject();
}

}  // namespace

std::string render_sarif(const std::vector<FileReport>& reports, const ReportOptions& options) {
    rapidjson::StringBuffer buffer;
    Writer w(buffer);
    w.SetIndent(' ', 2);
    w.StartObject();
    string(w, "$schema", "https://json.schemastore.org/sarif-2.1.0.json");
    string(w, "version", "2.1.0");
    key(w, "runs");
    w.StartArray();
    w.StartObject();
    key(w, "tool");
    w.StartObject();
    key(w, "driver");
    w.StartObject();
    string(w, "name", "armlint");
    string(w, "version", kVersion);
    string(w, "informationUri", kInformationUri);
    key(w, "rules");
    w.StartArray();
    for (const Rule& r : all_rules())
        write_rule(w, r);
    w.EndArray();
    w.EndObject();
    w.EndObject();
    write_base_ids(w, options);
    string(w, "columnKind", "unicodeCodePoints");
    write_invocation(w, reports);
    key(w, "results");
    w.StartArray();
    for (const FileReport& report : reports) {
        const Artifact file = artifact(report.path, options);
        for (const Diagnostic& d : report.diagnostics)
            write_result(w, file, d, options);
    }
    w.EndArray();
    w.EndObject();
    w.EndArray();
    w.EndObject();
    return std::string(buffer.GetString(), buffer.GetSize()) + "\n";
}

}  // namespace armlint
