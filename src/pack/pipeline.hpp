// A whole `armlint check` run, in three phases:
//   1. in parallel, per file: classify, check, collect the diagnostics and the file's facts;
//   2. sequentially: the pack index on the facts, and the cross-file rules on facts only. The
//      files they need and phase 1 did not read (each armature's model and its parents, the
//      armatures an ASM names) are read first, in parallel batches: a rules run that asks for
//      a file not read yet is taken back, the file is read, and the rules run again;
//   3. placing every diagnostic (it may point into other files) and one report per file.
// No printing and no exit statuses: the CLI renders the result.
#pragma once

#include <array>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "armlint/armature.hpp"
#include "armlint/diagnostic.hpp"
#include "armlint/grammar.hpp"
#include "armlint/sink.hpp"
#include "core/source_manager.hpp"
#include "pack/discover.hpp"

namespace armlint {

struct RunOptions {
    std::vector<std::string> paths;
    std::string stdin_name = "<stdin>";
    const std::string* stdin_bytes = nullptr;  // when `-` is one of the paths
    DiscoveryOptions discovery;
    std::function<FileRules(const Input&)> rules_for;  // the policy of each file
    unsigned jobs = 0;                                 // 0: one per core
    std::vector<std::string> asset_folders;            // --assets: parents from elsewhere
    ForgeTarget forge = kDefaultForgeTarget;           // --forge
    std::size_t max_depth = kDefaultMaxDepth;          // --max-depth (rule S008)
    Severity lowest_shown = Severity::info;            // --severity, for unreadable files too
    // The ASM parameters the mod's code supplies (configuration `asm-parameters`), if declared.
    bool asm_parameters_declared = false;
    std::vector<std::string> asm_parameters;
    // --fix/--diff: work out each file's fixed text (safe fixes, and unsafe ones too when
    // unsafe_fixes), into FileReport::fixed_text, while the file is checked (phase 1). With
    // write_fixed (--fix), the fixed text is handed to it (the CLI writes files; the pipeline
    // does not), and the file is reported, and judged by the pack rules, as fixed.
    bool fix = false;
    bool unsafe_fixes = false;
    // Writes `text` to the file at `path`; false and `error` when it cannot.
    std::function<bool(const std::string& path, const std::string& text, std::string& error)>
        write_fixed;
    // Unsaved text of files on disk (`armlint lsp`'s open buffers), by absolute path: every
    // file of the run that has one is read from it instead of the disk. May be null.
    std::shared_ptr<const Overlays> overlays;
    // Called from the checking threads as files finish (done, total); may be empty.
    std::function<void(std::size_t, std::size_t)> progress;
};

struct PackSummary {
    // Files read, by the kind their content has (models: read for the cross-file rules).
    std::array<std::size_t, kFileKinds> read{};
    std::size_t read_of(FileKind kind) const { return read[static_cast<std::size_t>(kind)]; }
    std::size_t matched = 0;  // armatures checked against their model
    std::size_t archives = 0;
    std::size_t skipped = 0;  // named files that are no armature, ASM or model
};

struct RunResult {
    std::vector<FileReport> reports;  // in path order: checked files, models with findings,
                                      // and what could not be read
    Discovery discovery;              // warnings, skipped folders (its inputs moved out)
    PackSummary pack;
    // With RunOptions::fix: files fixed that have nothing left to report (a model read for the
    // pack rules), for the count of fixes.
    std::vector<FileReport> fixed_unreported;
    // How long each phase took, in order (seconds of wall time): what ARMLINT_TIMINGS=1 prints.
    std::vector<std::pair<const char*, double>> timings;
};

RunResult run_check(const RunOptions& options);

}  // namespace armlint
