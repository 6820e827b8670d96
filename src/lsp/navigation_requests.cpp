// textDocument/definition and textDocument/documentSymbol over the open buffers (navigation.hpp
// finds the places; this turns them into LSP locations and symbols).
#include "lsp/file_texts.hpp"
#include "lsp/grammar_path.hpp"
#include "lsp/navigation.hpp"
#include "lsp/session.hpp"
#include "lsp/uri.hpp"

namespace armlint::lsp {

namespace {

void write_symbol(JsonWriter& w, const Symbol& s, const LineIndex& index) {
    w.StartObject();
    w.Key("name");
    write_string(w, s.name);
    w.Key("kind");
    w.Int(s.kind);
    w.Key("range");
    write_range(w, index.position(s.begin), index.position(s.end));
    w.Key("selectionRange");
    write_range(w, index.position(s.begin), index.position(s.end));
    if (!s.children.empty()) {
        w.Key("children");
        w.StartArray();
        for (const Symbol& child : s.children)
            write_symbol(w, child, index);
        w.EndArray();
    }
    w.EndObject();
}

}  // namespace

Answer Session::definition(const Value* params) {
    const auto uri = string_at(member(params, "textDocument"), "uri");
    const std::optional<LspPosition> position = position_of(member(params, "position"));
    if (!uri || !position) {
        return Answer::error(ErrorCode::invalid_params,
                             "definition needs textDocument and position");
    }
    const std::optional<Document> doc = documents_.find(std::string(*uri));
    if (!doc) return {};
    FileTexts texts(documents_.overlays());
    const TextOf text_of = [&](const std::string& path) -> std::shared_ptr<const std::string> {
        const IndexedText* t = texts.of(path);
        return t ? t->text : nullptr;
    };
    const std::optional<Place> place =
        definition_at(doc->path, *doc->text, kind_of_document(doc->path, *doc->text),
                      LineIndex(*doc->text).offset(*position), text_of);
    if (!place) return {};
    const IndexedText* target = texts.of(place->path);
    if (target == nullptr) return {};
    const std::optional<Document> open = documents_.at_path(place->path);
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("uri");
    write_string(w, open ? open->uri : uri_of_path(place->path));
    w.Key("range");
    write_range(w, target->index.position(place->begin), target->index.position(place->end));
    w.EndObject();
    return Answer::of(std::string(buffer.GetString(), buffer.GetSize()));
}

Answer Session::document_symbol(const Value* params) {
    const auto uri = string_at(member(params, "textDocument"), "uri");
    if (!uri) return Answer::error(ErrorCode::invalid_params, "documentSymbol needs textDocument");
    const std::optional<Document> doc = documents_.find(std::string(*uri));
    if (!doc) return {};
    const LineIndex index(*doc->text);
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartArray();
    for (const Symbol& s : document_symbols(*doc->text, kind_of_document(doc->path, *doc->text)))
        write_symbol(w, s, index);
    w.EndArray();
    return Answer::of(std::string(buffer.GetString(), buffer.GetSize()));
}

}  // namespace armlint::lsp
