// textDocument/completion: completion.hpp's items as a CompletionList, each with the edit that
// replaces the key or value under the cursor (quotes included).
#include "lsp/completion.hpp"
#include "lsp/file_texts.hpp"
#include "lsp/grammar_path.hpp"
#include "lsp/session.hpp"
#include "pack/resource_location.hpp"

namespace armlint::lsp {

namespace {

void write_item(JsonWriter& w, const CompletionItem& item, const LineIndex& index) {
    w.StartObject();
    w.Key("label");
    write_string(w, item.label);
    w.Key("kind");
    w.Int(item.kind);
    if (!item.detail.empty()) {
        w.Key("detail");
        write_string(w, item.detail);
    }
    if (!item.documentation.empty()) {
        w.Key("documentation");
        w.StartObject();
        w.Key("kind");
        w.String("markdown");
        w.Key("value");
        write_string(w, item.documentation);
        w.EndObject();
    }
    w.Key("filterText");
    write_string(w, item.new_text);
    w.Key("textEdit");
    w.StartObject();
    w.Key("range");
    write_range(w, index.position(item.begin), index.position(item.end));
    w.Key("newText");
    write_string(w, item.new_text);
    w.EndObject();
    w.EndObject();
}

}  // namespace

Answer Session::completion(const Value* params) {
    const std::optional<TextPosition> at = text_position(params);
    if (!at) return Answer::without_position("completion");
    const std::optional<Document> doc = documents_.find(at->uri);
    if (!doc) return Answer::of("[]");
    const FileKind kind = kind_of_document(doc->path, *doc->text);
    std::vector<PackClip> clips;
    if (kind == FileKind::state_machine) {
        if (const auto file = pack::split_asset_path(doc->path, "", ".json")) {
            FileTexts texts(documents_.overlays());
            clips = pack_clips(file->pack_root, [&](const std::string& path) {
                const IndexedText* t = texts.of(path);
                return t ? *t->text : std::string();
            });
        }
    }
    const LineIndex index(*doc->text);
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("isIncomplete");
    w.Bool(false);
    w.Key("items");
    w.StartArray();
    for (const CompletionItem& item :
         completions(*doc->text, kind, index.offset(at->position), clips)) {
        write_item(w, item, index);
    }
    w.EndArray();
    w.EndObject();
    return Answer::of(std::string(buffer.GetString(), buffer.GetSize()));
}

}  // namespace armlint::lsp
