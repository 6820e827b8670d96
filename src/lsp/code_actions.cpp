// textDocument/codeAction: each fix of the diagnostics under the range as a quickfix (unsafe
// ones say so and are never preferred), and source.fixAll.armlint: what `armlint check --fix`
// makes of the buffer (the safe fixes, round after round), as one edit.
#include <filesystem>

#include "fix/fix_loop.hpp"
#include "lsp/lsp_diagnostic.hpp"
#include "lsp/session.hpp"

namespace armlint::lsp {

namespace {

constexpr std::string_view kFixAll = "source.fixAll.armlint";

// Whether the client's `only` (absent: every kind) asks for actions of `kind`: a kind is
// wanted by itself and by each of its parents ("source" wants "source.fixAll.armlint").
bool wanted(const Value* only, std::string_view kind) {
    if (only == nullptr || !only->IsArray()) return true;
    for (const Value& o : only->GetArray()) {
        if (!o.IsString()) continue;
        const std::string_view prefix(o.GetString(), o.GetStringLength());
        if (kind == prefix || (kind.starts_with(prefix) && kind[prefix.size()] == '.')) {
            return true;
        }
    }
    return false;
}

void write_text_edit(JsonWriter& w, const LineIndex& index, std::size_t begin, std::size_t end,
                     std::string_view text) {
    w.StartObject();
    w.Key("range");
    write_range(w, index.position(begin), index.position(end));
    w.Key("newText");
    write_string(w, text);
    w.EndObject();
}

// {"changes": {uri: [edits]}}; `edits` writes the array's elements.
template <typename Edits>
void write_workspace_edit(JsonWriter& w, const std::string& uri, Edits edits) {
    w.StartObject();
    w.Key("changes");
    w.StartObject();
    write_key(w, uri);
    w.StartArray();
    edits();
    w.EndArray();
    w.EndObject();
    w.EndObject();
}

void write_quickfix(JsonWriter& w, const Diagnostic& d, const std::string& uri,
                    const IndexedText& text, FileTexts& texts) {
    const Rule& rule = rule_info(d.rule);
    const bool safe = d.fix->applicability == Applicability::safe;
    w.StartObject();
    w.Key("title");
    write_string(w, std::string("Fix ") + std::string(rule.code) + " (" + std::string(rule.name) +
                        ")" + (safe ? "" : ": unsafe, check the result"));
    w.Key("kind");
    w.String("quickfix");
    w.Key("isPreferred");
    w.Bool(safe);
    w.Key("diagnostics");
    w.StartArray();
    write_diagnostic(w, d, uri, text, texts);
    w.EndArray();
    w.Key("edit");
    write_workspace_edit(w, uri, [&] {
        for (const Edit& e : d.fix->edits)
            write_text_edit(w, text.index, e.span.begin, e.span.end, e.content);
    });
    w.EndObject();
}

// The smallest single edit that turns `before` into `after`, cut at character boundaries.
void write_whole_edit(JsonWriter& w, const LineIndex& index, std::string_view before,
                      std::string_view after) {
    auto continuation = [](char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; };
    std::size_t head = 0;
    while (head < before.size() && head < after.size() && before[head] == after[head])
        ++head;
    while (head > 0 && head < before.size() && continuation(before[head]))
        --head;
    std::size_t tail = 0;
    while (tail < before.size() - head && tail < after.size() - head &&
           before[before.size() - 1 - tail] == after[after.size() - 1 - tail]) {
        ++tail;
    }
    while (tail > 0 && continuation(before[before.size() - tail]))
        --tail;
    write_text_edit(w, index, head, before.size() - tail,
                    after.substr(head, after.size() - tail - head));
}

}  // namespace

Answer Session::code_action(const Value* params) {
    const auto uri = string_at(member(params, "textDocument"), "uri");
    const std::optional<LspPosition> start = position_of(member(member(params, "range"), "start"));
    const std::optional<LspPosition> end = position_of(member(member(params, "range"), "end"));
    if (!uri || !start || !end) {
        return Answer::error(ErrorCode::invalid_params, "codeAction needs textDocument and range");
    }
    const Value* only = member(member(params, "context"), "only");
    const std::optional<Document> doc = documents_.find(std::string(*uri));
    const std::shared_ptr<const Verdict> verdict = verdicts_.find(std::string(*uri));
    // Fixes are byte edits of the text they were found in: none for a newer text.
    if (!doc || !verdict || verdict->text != doc->text) return Answer::of("[]");
    const IndexedText text(doc->text);
    FileTexts texts(documents_.overlays());
    std::size_t from = text.index.offset(*start), to = text.index.offset(*end);
    if (to < from) std::swap(from, to);
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartArray();
    for (const Diagnostic& d : verdict->diagnostics) {
        if (!d.fix || d.fix->edits.empty() || !wanted(only, "quickfix")) continue;
        if (d.span.end < from || d.span.begin > to) continue;
        write_quickfix(w, d, std::string(*uri), text, texts);
    }
    if (wanted(only, kFixAll) && fix::has_fixes(verdict->diagnostics, false)) {
        const RunResult fixed = hooks_.check({doc->path, documents_.overlays(), true}).result;
        for (const FileReport& r : fixed.reports) {
            // The buffer's own report: its file's, or standard input's when it is not saved.
            const bool own =
                r.origin == FileReport::Origin::standard_input ||
                (r.origin == FileReport::Origin::file &&
                 std::filesystem::absolute(r.file_path).lexically_normal() == doc->path);
            if (!own || !r.fixed_text || *r.fixed_text == *doc->text) continue;
            w.StartObject();
            w.Key("title");
            w.String("Fix all armlint safe fixes (as armlint check --fix)");
            w.Key("kind");
            write_string(w, kFixAll);
            w.Key("edit");
            write_workspace_edit(w, std::string(*uri), [&] {
                write_whole_edit(w, text.index, *doc->text, *r.fixed_text);
            });
            w.EndObject();
            break;
        }
    }
    w.EndArray();
    return Answer::of(std::string(buffer.GetString(), buffer.GetSize()));
}

}  // namespace armlint::lsp
