// What a JSON file is, from its top-level keys: the kind a named file is checked as when its
// folder does not say (or says otherwise: Solar keeps an ASM under armatures/). Reads only as far
// as the first key that decides, usually the first bytes of the file.
#pragma once

#include <cstdint>

#include <optional>

#include "armlint/facts.hpp"
#include "armlint/source.hpp"

namespace armlint {

enum class ContentKind : std::uint8_t {
    armature,       // `joints`, or `clips` whose entries are objects
    state_machine,  // `states`, `start_state`, `transitions`, `parameters`, or clips as strings
    block_model,    // `parent`, `elements`, `textures`, `display`, ...
    blockstate,     // `variants`, `multipart`, `forge_marker`
    other_object,   // an object with none of these keys (sounds.json, a lang file in JSON)
    unknown,        // not JSON, empty, or not an object: only a full check can say
};

ContentKind sniff_content(Source& source);

// The kind a file is checked as, from where it sits and what it holds; nothing for a file that
// is no armature, ASM or model (a blockstate, sounds.json): it is skipped.
struct KindVerdict {
    std::optional<FileKind> kind;
    bool kept_in_other_folder = false;  // an ASM under armatures/, an armature elsewhere
};
KindVerdict judge_kind(Source& source, FileKind folder_kind, Placement placement);

}  // namespace armlint
