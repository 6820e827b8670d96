// Checking one file: stream its bytes through RapidJSON's SAX reader, walk its kind's grammar
// and collect diagnostics in a DiagnosticSink, the facts the cross-file rules need, and, on
// request, the in-memory Armature for the evaluator.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/block_model.hpp"
#include "armlint/diagnostic.hpp"
#include "armlint/facts.hpp"
#include "armlint/grammar.hpp"
#include "armlint/sink.hpp"
#include "armlint/source.hpp"
#include "armlint/state_machine.hpp"

namespace armlint {

struct CheckOptions {
    bool build_armature = false;        // keep joints, clips and samples for `armlint sample`
    bool build_state_machine = false;   // keep an ASM's parameters, clips, states, ...
    bool build_model_geometry = false;  // keep a model's elements and textures, for pictures
    // The ASM parameters the mod's code supplies (configuration `asm-parameters`). When declared,
    // an undefined `#parameter` not in it is an error (A712) instead of an info (A711).
    bool asm_parameters_declared = false;
    std::vector<std::string> asm_parameters;
    ForgeTarget forge = kDefaultForgeTarget;  // --forge: the variables Forge knows
    FileRules rules;  // the policy for this file (default: every rule, as shipped)
    std::size_t max_diagnostics = kDefaultDiagnosticCap;  // warnings and infos kept per file
    std::size_t chunk_size = 64 * 1024;                   // bytes read at a time
    std::size_t max_depth = kDefaultMaxDepth;             // --max-depth: rule S008's limit
    // Read runs of plain decimals in number lists in place (json/plain_decimal.hpp), and let a
    // model's bounded number lists take the fast path. False: every number goes through
    // RapidJSON and the walker's slow path, the reference the tests compare them with.
    bool number_runs = true;
    // The file's content is of another kind than its folder says (an ASM under armatures/,
    // S011; an armature elsewhere, S012): said once, as an info, at the first byte.
    bool kept_in_other_folder = false;
};

// One file checked on its own: its diagnostics so far (the pack rules may add to them), its
// facts, and the Armature when asked for and the file was read to the end.
struct FileCheck {
    DiagnosticSink sink;
    FileFacts facts;
    std::optional<Armature> armature;
    // When asked for, the file is an ASM and it was read to the end.
    std::optional<StateMachine> state_machine;
    // When asked for, the file is a model whose top-level object was read to its end.
    std::optional<ModelGeometry> model_geometry;
};

// Checks `source` as a file of `kind`. An armature that turns out to be an animation state
// machine is reported as such (rule S011).
FileCheck check_file(Source& source, FileKind kind, const CheckOptions& options = {});

// check_file for a file under armatures/: an ASM there is checked as an ASM (S011).
FileCheck check_source(Source& source, const CheckOptions& options = {});

// The kept diagnostics of a sink, in file order (by the offset each points at).
std::vector<Diagnostic> take_in_file_order(DiagnosticSink& sink, Tally& tally);

// Resolves every diagnostic's byte span to line:column and copies its source line, reading
// `source` again. Call it only for files that have diagnostics. Related spans in other files
// (span.file != kThisFile) are left for locate_related (source_manager.hpp).
void locate(Source& source, std::vector<Diagnostic>& diagnostics);

}  // namespace armlint
