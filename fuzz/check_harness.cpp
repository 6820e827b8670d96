#include "check_harness.hpp"

#include <string>
#include <vector>

#include "armlint/check.hpp"
#include "invariants.hpp"

namespace armlint::fuzz {

namespace {

constexpr const char* kPath = "fuzz/input.json";

struct Checked {
    std::vector<Diagnostic> diagnostics;
    Tally tally;
    FileFacts facts;
};

Checked check_at(std::string_view bytes, FileKind kind, std::size_t chunk_size) {
    MemorySource source(kPath, std::string(bytes));
    CheckOptions options;
    options.chunk_size = chunk_size;
    options.build_model_geometry = true;  // the pictures' reading of a model runs too
    FileCheck file = check_file(source, kind, options);
    Checked out;
    out.diagnostics = take_in_file_order(file.sink, out.tally);
    out.facts = std::move(file.facts);
    return out;
}

void require_same(const Checked& reference, const Checked& other) {
    require(same_diagnostics(reference.diagnostics, other.diagnostics),
            "the diagnostics depend on the chunk size:\n" + describe(reference.diagnostics) +
                "-- at another chunk size --\n" + describe(other.diagnostics));
    require(same_tally(reference.tally, other.tally), "the counts depend on the chunk size");
    require(reference.facts.syntax_ok == other.facts.syntax_ok &&
                reference.facts.kind == other.facts.kind,
            "the file's facts depend on the chunk size");
}

}  // namespace

std::uint32_t input_hash(std::string_view bytes) {
    std::uint32_t h = 2166136261u;
    for (char c : bytes)
        h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    return h;
}

void check_everywhere(std::string_view bytes, FileKind kind, std::size_t chunk_size) {
    Checked reference = check_at(bytes, kind, CheckOptions{}.chunk_size);
    require_same(reference, check_at(bytes, kind, chunk_size));
    require_same(reference, check_at(bytes, kind, 1));
    MemorySource source(kPath, std::string(bytes));
    locate(source, reference.diagnostics);
    require_located(bytes, reference.diagnostics);
    std::vector<FileReport> reports(1);
    reports[0].path = kPath;
    reports[0].diagnostics = std::move(reference.diagnostics);
    reports[0].tally = reference.tally;
    require_renderable(reports);
}

}  // namespace armlint::fuzz
