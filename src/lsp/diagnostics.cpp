// The checking thread's job: one document checked as `armlint check FILE` checks it (its pack,
// its configuration, the files whose verdict depends on it), with every open buffer read from
// memory, and the diagnostics of each file the check reported on published.
#include <filesystem>
#include <set>

#include "armlint/report.hpp"
#include "lsp/lsp_diagnostic.hpp"
#include "lsp/session.hpp"
#include "lsp/uri.hpp"

namespace armlint::lsp {

namespace {

std::string absolute(const std::string& path) {
    std::error_code ec;
    return std::filesystem::absolute(path, ec).lexically_normal().generic_string();
}

const Document* open_at(const std::vector<Document>& open, const std::string& path) {
    for (const Document& d : open) {
        if (d.path == path) return &d;
    }
    return nullptr;
}

std::shared_ptr<const Overlays> overlays_of(const std::vector<Document>& open) {
    auto overlays = std::make_shared<Overlays>();
    for (const Document& d : open)
        (*overlays)[d.path] = d.text;
    return overlays;
}

std::string diagnostics_json(const FileReport& report, const std::string& uri,
                             const IndexedText& text, FileTexts& texts) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartArray();
    if (report.unreadable) write_unreadable(w, unreadable_message(report));
    for (const Diagnostic& d : report.diagnostics)
        write_diagnostic(w, d, uri, text, texts);
    w.EndArray();
    return {buffer.GetString(), buffer.GetSize()};
}

}  // namespace

void Session::publish(const std::string& uri, std::int64_t version,
                      const std::string& diagnostics) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("uri");
    write_string(w, uri);
    if (version >= 0) {
        w.Key("version");
        w.Int64(version);
    }
    w.EndObject();
    std::string params(buffer.GetString(), buffer.GetSize());
    params.pop_back();
    transport_.notify("textDocument/publishDiagnostics",
                      params + R"(,"diagnostics":)" + diagnostics + "}");
}

void Session::tell_configuration_problem(const std::string& problem) {
    // Once per problem, not once per keystroke.
    if (problem == configuration_problem_) return;
    configuration_problem_ = problem;
    if (problem.empty()) return;
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("type");
    w.Int(2);  // warning
    w.Key("message");
    write_string(w,
                 "armlint: the configuration cannot be used, files are checked with the "
                 "defaults:\n" +
                     problem);
    w.EndObject();
    transport_.notify("window/showMessage", {buffer.GetString(), buffer.GetSize()});
}

std::optional<std::string> Session::publish_report(const FileReport& report, const Document& root,
                                                   const std::vector<Document>& open,
                                                   FileTexts& texts) {
    if (report.origin == FileReport::Origin::archive_member) return std::nullopt;  // in a jar
    // Standard input is the buffer not saved yet; an unreadable file has only its name.
    const std::string path =
        report.origin == FileReport::Origin::standard_input
            ? root.path
            : absolute(report.file_path.empty() ? report.path : report.file_path);
    const Document* doc = open_at(open, path);
    if (doc != nullptr && doc->uri != root.uri) {
        // Another open buffer, edited since this check read it: its own check is pending.
        const std::optional<Document> current = documents_.find(doc->uri);
        if (!current || current->text != doc->text) return std::nullopt;
    }
    const IndexedText* text = texts.of(path);
    if (text == nullptr && !report.unreadable) return std::nullopt;
    const std::string uri = doc ? doc->uri : uri_of_path(path);
    if (doc != nullptr) {
        // Kept for the requests (only open documents get them), before the client can ask
        // about what it is sent.
        auto verdict = std::make_shared<Verdict>();
        verdict->text = doc->text;
        verdict->diagnostics = report.diagnostics;
        verdicts_.set(uri, std::move(verdict));
    }
    static const IndexedText kEmpty(std::make_shared<const std::string>());
    publish(uri, doc ? doc->version : -1,
            diagnostics_json(report, uri, text ? *text : kEmpty, texts));
    return uri;
}

void Session::check_and_publish(const std::string& uri) {
    const std::vector<Document> open = documents_.all();
    const Document* root = nullptr;
    for (const Document& d : open) {
        if (d.uri == uri) root = &d;
    }
    if (root == nullptr) return;  // closed since
    const std::shared_ptr<const Overlays> overlays = overlays_of(open);
    RunResult result;
    try {
        EditorCheck check = hooks_.check({root->path, overlays, false});
        result = std::move(check.result);
        tell_configuration_problem(check.configuration_problem);
    } catch (const std::exception& e) {
        return log("armlint could not check " + root->path + ": " + e.what());
    }
    std::lock_guard lock(publish_mutex_);
    const std::optional<Document> now = documents_.find(uri);
    // Edited (or closed) while it was checked: the newer text's check is pending.
    if (!now || now->text != root->text) return;
    FileTexts texts(overlays);
    std::set<std::string> published;
    for (const FileReport& report : result.reports) {
        if (auto file_uri = publish_report(report, *root, open, texts)) published.insert(*file_uri);
    }
    if (!published.count(uri)) {
        // Not an animation file (a blockstate, a texture's .json): nothing to say about it.
        publish(uri, root->version, "[]");
        verdicts_.erase(uri);
    }
    for (const std::string& gone : verdicts_.replace_published(uri, published)) {
        if (documents_.find(gone)) continue;  // its own check speaks for it
        publish(gone, -1, "[]");
        verdicts_.erase(gone);
    }
}

}  // namespace armlint::lsp
