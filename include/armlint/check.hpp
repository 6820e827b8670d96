// Checking one armature file: stream its bytes through RapidJSON's SAX reader, walk the grammar
// table and collect diagnostics (and, on request, the in-memory Armature for the evaluator).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/diagnostic.hpp"
#include "armlint/sink.hpp"
#include "armlint/source.hpp"

namespace armlint {

struct CheckOptions {
    bool build_armature = false;  // keep joints, clips and samples for `armlint sample`
    FileRules rules;              // the policy for this file (default: every rule, as shipped)
    std::size_t max_diagnostics = kDefaultDiagnosticCap;  // warnings and infos kept per file
    std::size_t chunk_size = 64 * 1024;                   // bytes read at a time
};

struct CheckResult {
    std::vector<Diagnostic> diagnostics;  // kept, in file order, without discarded ones
    Tally tally;                          // everything the policy kept, capped or not
    bool syntax_ok = false;               // the whole file was read as JSON
    std::optional<Armature> armature;     // when requested and the file was read to the end
    bool has_errors() const { return tally.errors > 0; }
};

CheckResult check_source(Source& source, const CheckOptions& options = {});

// Resolves every diagnostic's byte span to line:column and copies its source line, reading
// `source` again. Call it only for files that have diagnostics.
void locate(Source& source, std::vector<Diagnostic>& diagnostics);

}  // namespace armlint
