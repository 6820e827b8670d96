// One file's way through the pipeline (pack/pipeline.cpp): phase 1 reads and checks it (with
// --fix, fixes it in memory first and checks what the fix leaves), phase 3 places its
// diagnostics and makes its report.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armlint/check.hpp"
#include "core/source_manager.hpp"
#include "pack/pipeline.hpp"

namespace armlint {

// --fix and --diff: a file's bytes, what its fixes make of them, and whether the fixed text is
// what the file now holds (written, or standard input, whose fixed text the CLI prints).
struct FixedFile {
    std::string original;
    std::string text;
    std::vector<RuleId> rules;
    bool applied = false;
    std::string error;  // why it could not be written
};

// One file's check, kept from phase 1 to phase 3.
struct TrackedFile {
    Input input;
    std::unique_ptr<FileCheck> check;  // nullptr: unreadable
    std::string read_error;
    bool reported = true;  // models only when phase 2 reports something on them
    bool quiet = false;    // read for another file's rules: its own findings are not wanted
    // Read ahead, in phase 1, as the model of an armature read beside it: it counts (is
    // reported, is in the summary) only once the pack rules ask for it.
    bool speculative = false;
    bool skipped = false;  // a named file that is no armature, ASM or model
    std::optional<FixedFile> fixed;
    // A small file with diagnostics keeps the bytes it was checked in until its report
    // places them (one open per file); a file that gets its first ones in phase 2 is read
    // again then.
    std::optional<std::string> bytes;
};

// Reads and checks one file (its diagnostics are placed at the end, in finish_file()). With
// --fix, the file is fixed first and what is checked is what the fix leaves.
void check_one(const SourceManager& sources, const RunOptions& options, TrackedFile& file);
// check_one for each file, in parallel (RunOptions::jobs), reporting progress.
void check_all(const SourceManager& sources, const RunOptions& options,
               std::vector<TrackedFile*>& files);
// Phase 3 for one file: its report, with every diagnostic the sink kept (phase 1's and phase
// 2's) placed at its line and column in one read of the file.
FileReport finish_file(const SourceManager& sources, const RunOptions& options, TrackedFile& file);

}  // namespace armlint
