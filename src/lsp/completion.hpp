// What may be typed at a place of a document: the keys the grammar allows there (those not
// written yet), an enumeration's values (`variable`, `interpolation`, ...), the joint names of
// the file in `joint_clips`, state names in `transitions` and `start_state`, an ASM's `#clip`
// and `#param` names, and the `<model>@<clip>` references the pack's armatures resolve.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/facts.hpp"

namespace armlint::lsp {

struct CompletionItem {
    std::string label;
    int kind = 0;  // an LSP CompletionItemKind
    std::string detail;
    std::string documentation;  // Markdown
    std::string new_text;       // replaces [begin, end)
    std::size_t begin = 0, end = 0;
};

// A clip of an armature of the pack, as an ASM names it.
struct PackClip {
    std::string reference;  // `ns:path@clip`
    std::string armature;   // the file, for the item's detail
};

std::vector<CompletionItem> completions(std::string_view text, FileKind kind, std::size_t offset,
                                        const std::vector<PackClip>& pack_clips);

// The clips of the armatures of the pack `pack_root` (`.../` above `assets/`), each file read
// through `read` (an open buffer or the disk); at most `limit` files are read.
std::vector<PackClip> pack_clips(const std::string& pack_root,
                                 const std::function<std::string(const std::string&)>& read,
                                 std::size_t limit = 2000);

}  // namespace armlint::lsp
