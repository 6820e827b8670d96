#include "lsp/json.hpp"

#include "armlint/utf8.hpp"

namespace armlint::lsp {

const Value* member(const Value* v, const char* name) {
    if (v == nullptr || !v->IsObject()) return nullptr;
    const auto it = v->FindMember(name);
    return it == v->MemberEnd() ? nullptr : &it->value;
}

std::optional<std::string_view> string_at(const Value* v, const char* name) {
    const Value* m = member(v, name);
    if (m == nullptr || !m->IsString()) return std::nullopt;
    return std::string_view(m->GetString(), m->GetStringLength());
}

std::optional<std::int64_t> integer_at(const Value* v, const char* name) {
    const Value* m = member(v, name);
    if (m == nullptr || !m->IsInt64()) return std::nullopt;
    return m->GetInt64();
}

std::optional<LspPosition> position_of(const Value* v) {
    const Value* line = member(v, "line");
    const Value* character = member(v, "character");
    if (line == nullptr || character == nullptr || !line->IsUint() || !character->IsUint()) {
        return std::nullopt;
    }
    return LspPosition{line->GetUint(), character->GetUint()};
}

std::optional<TextPosition> text_position(const Value* params) {
    const std::optional<std::string_view> uri = string_at(member(params, "textDocument"), "uri");
    const std::optional<LspPosition> position = position_of(member(params, "position"));
    if (!uri || !position) return std::nullopt;
    return TextPosition{std::string(*uri), *position};
}

void write_string(JsonWriter& w, std::string_view s) {
    // A file's bytes may be any bytes; the protocol's strings are UTF-8.
    if (!is_valid_utf8(s)) {
        const std::string valid = valid_utf8(s);
        w.String(valid.data(), static_cast<rapidjson::SizeType>(valid.size()));
        return;
    }
    w.String(s.data(), static_cast<rapidjson::SizeType>(s.size()));
}

void write_key(JsonWriter& w, std::string_view key) {
    w.Key(key.data(), static_cast<rapidjson::SizeType>(key.size()));
}

void write_position(JsonWriter& w, LspPosition p) {
    w.StartObject();
    w.Key("line");
    w.Uint(p.line);
    w.Key("character");
    w.Uint(p.character);
    w.EndObject();
}

void write_range(JsonWriter& w, LspPosition start, LspPosition end) {
    w.StartObject();
    w.Key("start");
    write_position(w, start);
    w.Key("end");
    write_position(w, end);
    w.EndObject();
}

}  // namespace armlint::lsp
