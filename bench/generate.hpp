// Deterministic generator of synthetic, valid armature files for the benchmark: one large file
// of a chosen size and a pack of small files in Forge's `assets/<ns>/armatures/` layout. Every
// file it writes passes `armlint check` with no diagnostic at all (the benchmark verifies this).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace armlint::bench {

struct Inputs {
    std::string large_path;               // one large armature file
    std::uint64_t large_bytes = 0;        // its size
    std::string pack_dir;                 // the folder holding assets/<ns>/{armatures,models}/...
    std::vector<std::string> pack_files;  // every file of the pack (armatures, models), sorted
    std::vector<std::string> pack_armatures;  // of those, the armatures
    std::uint64_t pack_bytes = 0;             // the size of all of them
    std::string pack_jar;                     // the same pack as a mod jar
    // The pack's armatures alone, each with up to six samples written as strings: every file
    // has that many K108 warnings and an M601 (no model), for a run that prints its diagnostics.
    std::string noisy_dir;
    std::vector<std::string> noisy_files;
    std::uint64_t noisy_bytes = 0;
    bool reused = false;  // found in `dir` from an earlier run
};

// Writes one pretty-printed armature file of about `target_bytes` (it stops at the first clip
// that reaches the size) and returns its size.
std::uint64_t write_large_file(const std::string& path, std::uint64_t target_bytes);

// Writes `count` small armature files (1 to 3 KB each) under
// `dir`/assets/<ns>/armatures/block/ across a few namespaces, each with its model under
// models/block/ (every element index in range); returns the armatures' paths, sorted.
std::vector<std::string> write_pack(const std::string& dir, std::size_t count);

// Makes both inputs under `dir` (large.json and pack/), or reuses them when a manifest written
// by an earlier run with the same parameters is there and the sizes on disk still match.
Inputs prepare_inputs(const std::string& dir, std::uint64_t large_target, std::size_t pack_count);

}  // namespace armlint::bench
