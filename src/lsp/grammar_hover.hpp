// Hover on a key or a value: what the grammar says it is (the same documentation as the JSON
// Schema), and for an enumeration's value what that value means.
#pragma once

#include <optional>
#include <string>

#include "armlint/grammar.hpp"
#include "lsp/json_cursor.hpp"

namespace armlint::lsp {

// Markdown; none where the grammar has nothing to say.
std::optional<std::string> grammar_hover(const Grammar& grammar, const Cursor& cursor);

}  // namespace armlint::lsp
