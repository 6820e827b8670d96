// The file kinds armlint reads, one row each: discovery (a pack folder says the kind),
// check_file (each kind's own check), the pack index, the pack line of the summary and
// `armlint schema` iterate this table rather than naming kinds.
//
// Adding a kind: a folder under src/kinds/ with its grammar, its handler (the rules that need
// only the file) and its check function (kinds/<kind>/check.hpp), its facts as one more
// alternative of FileFacts::of (include/armlint/facts.hpp), a FileKind value, and one row in
// registry.cpp. Cross-file rules on its facts go in src/pack/.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "armlint/check.hpp"
#include "json/lenient.hpp"

namespace armlint::kinds {

// Checks one file of the kind. `lenient`: the file is read through the patches of this
// lenient reading (json/lenient.hpp), or nullptr for the strict reading.
using CheckKind = FileCheck (*)(Source& source, const json::LenientReading* lenient,
                                const CheckOptions& options);

struct Kind {
    FileKind id;
    std::string_view name;    // in messages: "animation state machine"
    std::string_view folder;  // the pack folder Forge reads it from: assets/<ns>/<folder>/
    std::string_view noun;    // what the pack line counts: "state machine"
    bool counted_when_none;   // on the pack line even when none was read (ASMs: only when read)
    // Gson reads it in lenient mode: a file that is not JSON is read again as Gson reads it.
    // (Minecraft's model loader is not measured: models keep the strict reading.)
    bool lenient;
    CheckKind check;
    std::string (*schema)();  // its JSON Schema for editors; nullptr: none yet
};

// In the order the pack line names them.
std::span<const Kind> all_kinds();
const Kind& kind_info(FileKind id);
// The kind of a pack folder (`armatures`, `asms`, `models`), or nullptr.
const Kind* kind_of_folder(std::string_view folder);

}  // namespace armlint::kinds
