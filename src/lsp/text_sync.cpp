// The document notifications: the editor's buffers as the checks read them.
#include "lsp/session.hpp"
#include "lsp/uri.hpp"
#include "pack/input_path.hpp"

namespace armlint::lsp {

namespace {

// The URI of a TextDocumentIdentifier parameter.
std::optional<std::string> document_uri(const Value* params) {
    const auto uri = string_at(member(params, "textDocument"), "uri");
    if (!uri) return std::nullopt;
    return std::string(*uri);
}

// A contentChanges entry; none when it is malformed.
std::optional<TextChange> change_of(const Value& v) {
    const auto text = string_at(&v, "text");
    if (!text) return std::nullopt;
    TextChange change;
    change.text = std::string(*text);
    if (const Value* range = member(&v, "range")) {
        change.start = position_of(member(range, "start"));
        change.end = position_of(member(range, "end"));
        if (!change.start || !change.end) return std::nullopt;
    }
    return change;
}

}  // namespace

void Session::did_open(const Value* params) {
    const Value* item = member(params, "textDocument");
    const auto uri = string_at(item, "uri");
    const auto text = string_at(item, "text");
    const auto version = integer_at(item, "version");
    if (!uri || !text) return log("didOpen without textDocument.uri and text: ignored");
    const std::optional<std::string> path = path_of_uri(*uri);
    if (!path) return log("armlint checks files only (file:// URIs): " + std::string(*uri));
    documents_.open({std::string(*uri), real_path(*path), version.value_or(0),
                     std::make_shared<const std::string>(*text)});
    worker_->schedule(std::string(*uri));
}

void Session::did_change(const Value* params) {
    const std::optional<std::string> uri = document_uri(params);
    const auto version = integer_at(member(params, "textDocument"), "version");
    const Value* changes = member(params, "contentChanges");
    if (!uri || !version || changes == nullptr || !changes->IsArray()) {
        return log("didChange without textDocument.uri, version and contentChanges: ignored");
    }
    std::vector<TextChange> list;
    for (const Value& c : changes->GetArray()) {
        std::optional<TextChange> change = change_of(c);
        if (!change) return log("didChange with a malformed change: ignored");
        list.push_back(std::move(*change));
    }
    if (!documents_.change(*uri, *version, list)) {
        return log("didChange of a document that is not open: " + *uri);
    }
    worker_->schedule(*uri);
}

void Session::did_save(const Value* params) {
    if (const std::optional<std::string> uri = document_uri(params); uri && documents_.find(*uri)) {
        worker_->schedule(*uri);
    }
}

void Session::did_close(const Value* params) {
    const std::optional<std::string> uri = document_uri(params);
    if (!uri || !documents_.find(*uri)) return;
    {
        std::lock_guard lock(publish_mutex_);
        documents_.close(*uri);
        verdicts_.erase(*uri);
        verdicts_.replace_published(*uri, {});
        publish(*uri, -1, "[]");
    }
    // The other buffers may have been judged against its unsaved text: now the disk's counts.
    check_all_open();
}

void Session::did_change_watched_files(const Value*) {
    check_all_open();
}

}  // namespace armlint::lsp
