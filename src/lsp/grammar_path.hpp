// A document's kind, and the grammar node a JSON path leads to in it: what hover explains and
// completion offers, from the same table the checker walks (include/armlint/grammar.hpp).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "armlint/facts.hpp"
#include "armlint/grammar.hpp"
#include "lsp/json_cursor.hpp"

namespace armlint::lsp {

// What the document is: its content says first (an ASM under armatures/), then its folder.
FileKind kind_of_document(std::string_view path, std::string_view text);
const Grammar& grammar_of(FileKind kind);

// The node of the value `path` leads to (its last step is the value's key or index); none where
// the grammar does not know the way (an unknown key, below a tagged value).
std::optional<NodeId> node_at(const Grammar& grammar, const std::vector<PathStep>& path);

}  // namespace armlint::lsp
