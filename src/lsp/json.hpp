// Reading protocol messages (RapidJSON documents, parsed in place) and writing them (RapidJSON's
// Writer): small helpers that never throw and never assume a member is there.
#pragma once

#include <rapidjson/document.h>
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "lsp/positions.hpp"

namespace armlint::lsp {

using Value = rapidjson::Value;
using JsonWriter = rapidjson::Writer<rapidjson::StringBuffer>;

// The member `name` of an object; nullptr when `v` is no object or has no such member.
const Value* member(const Value* v, const char* name);
std::optional<std::string_view> string_at(const Value* v, const char* name);
std::optional<std::int64_t> integer_at(const Value* v, const char* name);
// A Position object ({"line", "character"}, both unsigned integers).
std::optional<LspPosition> position_of(const Value* v);
// What every request about a place in a document names: textDocument.uri and position.
struct TextPosition {
    std::string uri;
    LspPosition position;
};
std::optional<TextPosition> text_position(const Value* params);

void write_string(JsonWriter& w, std::string_view s);
void write_key(JsonWriter& w, std::string_view key);
void write_position(JsonWriter& w, LspPosition p);
void write_range(JsonWriter& w, LspPosition start, LspPosition end);

}  // namespace armlint::lsp
