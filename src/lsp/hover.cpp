// textDocument/hover: on a diagnostic, its rule's full text (`armlint explain`); elsewhere, what
// the grammar says of the key or value under the cursor.
#include <set>

#include "lsp/file_texts.hpp"
#include "lsp/grammar_hover.hpp"
#include "lsp/grammar_path.hpp"
#include "lsp/session.hpp"
#include "lsp/value_hover.hpp"

namespace armlint::lsp {

namespace {

// Whether `offset` is on the diagnostic's span (an empty span: at it).
bool covers(const Diagnostic& d, std::size_t offset) {
    return d.span.begin <= offset && (offset < d.span.end || offset == d.span.begin);
}

std::string hover_json(std::string_view kind, const std::string& text, LspPosition start,
                       LspPosition end) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("contents");
    w.StartObject();
    w.Key("kind");
    write_string(w, kind);
    w.Key("value");
    write_string(w, text);
    w.EndObject();
    w.Key("range");
    write_range(w, start, end);
    w.EndObject();
    return {buffer.GetString(), buffer.GetSize()};
}

}  // namespace

Answer Session::hover(const Value* params) {
    const std::optional<TextPosition> at = text_position(params);
    if (!at) return Answer::without_position("hover");
    const std::optional<Document> doc = documents_.find(at->uri);
    if (!doc) return {};
    const LineIndex index(*doc->text);
    const std::size_t offset = index.offset(at->position);
    const std::shared_ptr<const Verdict> verdict = verdicts_.find(at->uri);
    if (verdict && verdict->text == doc->text) {
        std::string text;
        std::set<RuleId> explained;
        std::size_t begin = offset, end = offset;
        for (const Diagnostic& d : verdict->diagnostics) {
            if (!covers(d, offset)) continue;
            if (text.empty()) begin = d.span.begin, end = d.span.end;
            text += (text.empty() ? "" : "\n\n") + d.message + "\n\n";
            if (explained.insert(d.rule).second) text += hooks_.explain(d.rule);
        }
        if (!text.empty()) {
            return Answer::of(
                hover_json("plaintext", text, index.position(begin), index.position(end)));
        }
    }
    const Cursor cursor = cursor_at(*doc->text, offset);
    const FileKind kind = kind_of_document(doc->path, *doc->text);
    std::optional<std::string> text;
    if (kind == FileKind::armature) text = joint_clip_hover(*doc->text, cursor);
    if (kind == FileKind::state_machine) {
        FileTexts texts(documents_.overlays());
        text = clip_reference_hover(doc->path, cursor, text_of(texts));
    }
    if (!text) text = grammar_hover(grammar_of(kind), cursor);
    if (text) {
        return Answer::of(hover_json("markdown", *text, index.position(cursor.begin),
                                     index.position(cursor.end)));
    }
    return {};
}

}  // namespace armlint::lsp
