// Go to definition and the outline, as byte spans in files: where a name in a document is
// defined (an ASM's `<model>@<clip>` in the armature, `#clip` and `#param` in the ASM, a state
// in `states`, a joint's element index in its model, a joint_clips name in `joints`), and the
// clips, joints, parameters and states a document declares.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/facts.hpp"
#include "lsp/file_texts.hpp"

namespace armlint::lsp {

struct Place {
    std::string path;  // absolute
    std::size_t begin = 0, end = 0;
};

std::optional<Place> definition_at(const std::string& path, std::string_view text, FileKind kind,
                                   std::size_t offset, const TextOf& text_of);

// One outline entry: a section (`clips`) with the names it declares as children.
struct Symbol {
    std::string name;
    int kind = 0;  // an LSP SymbolKind
    std::size_t begin = 0, end = 0;
    std::vector<Symbol> children;
};
std::vector<Symbol> document_symbols(std::string_view text, FileKind kind);

}  // namespace armlint::lsp
