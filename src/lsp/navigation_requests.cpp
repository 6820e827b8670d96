// textDocument/definition, references and documentSymbol over the open buffers (navigation.hpp
// and references.hpp find the places; this turns them into LSP locations and symbols).
#include "lsp/file_texts.hpp"
#include "lsp/grammar_path.hpp"
#include "lsp/navigation.hpp"
#include "lsp/references.hpp"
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

void write_location(JsonWriter& w, const Place& place, FileTexts& texts, const Documents& docs) {
    const IndexedText* target = texts.of(place.path);
    const std::optional<Document> open = docs.at_path(place.path);
    w.StartObject();
    w.Key("uri");
    write_string(w, open ? open->uri : uri_of_path(place.path));
    w.Key("range");
    if (target != nullptr) {
        write_range(w, target->index.position(place.begin), target->index.position(place.end));
    } else {
        write_range(w, {}, {});
    }
    w.EndObject();
}

}  // namespace

Answer Session::definition(const Value* params) {
    const std::optional<TextPosition> at = text_position(params);
    if (!at) return Answer::without_position("definition");
    const std::optional<Document> doc = documents_.find(at->uri);
    if (!doc) return {};
    FileTexts texts(documents_.overlays());
    const std::optional<Place> place =
        definition_at(doc->path, *doc->text, kind_of_document(doc->path, *doc->text),
                      LineIndex(*doc->text).offset(at->position), text_of(texts));
    if (!place || texts.of(place->path) == nullptr) return {};
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    write_location(w, *place, texts, documents_);
    return Answer::of(std::string(buffer.GetString(), buffer.GetSize()));
}

Answer Session::references(const Value* params) {
    const std::optional<TextPosition> at = text_position(params);
    if (!at) return Answer::without_position("references");
    const Value* declaration = member(member(params, "context"), "includeDeclaration");
    const bool include = declaration != nullptr && declaration->IsBool() && declaration->GetBool();
    const std::optional<Document> doc = documents_.find(at->uri);
    if (!doc) return Answer::of("[]");
    FileTexts texts(documents_.overlays());
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartArray();
    for (const Place& p :
         references_at(doc->path, *doc->text, kind_of_document(doc->path, *doc->text),
                       LineIndex(*doc->text).offset(at->position), include, text_of(texts))) {
        write_location(w, p, texts, documents_);
    }
    w.EndArray();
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
