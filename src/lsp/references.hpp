// textDocument/references' places: every use of the name under the cursor. In an ASM, a clip's
// or parameter's `#name` uses and a state's mentions in states, transitions and start_state; in
// an armature, a joint's joint_clips entries, and a clip's `<model>@<clip>` uses in the ASMs of
// the pack (under asms/).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "armlint/facts.hpp"
#include "lsp/navigation.hpp"

namespace armlint::lsp {

std::vector<Place> references_at(const std::string& path, std::string_view text, FileKind kind,
                                 std::size_t offset, bool include_declaration,
                                 const TextOf& text_of);

}  // namespace armlint::lsp
