// What every fuzz target asserts about armlint's answers, whatever the input: a failed
// invariant prints why and aborts, which libFuzzer reports as a finding with its input.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint::fuzz {

// Prints `what` to standard error and aborts when `ok` is false.
void require(bool ok, std::string_view what);

// The same diagnostics, field by field (spans as the checker made them, before locate()).
bool same_diagnostics(const std::vector<Diagnostic>& a, const std::vector<Diagnostic>& b);
bool same_tally(const Tally& a, const Tally& b);
// One line per diagnostic (rule, span, pointer, message), for the message of a failed check.
std::string describe(const std::vector<Diagnostic>& diagnostics);

// After locate(): every span of this file lies inside `bytes`, starts where it says, and its
// line:column is the one counted from the bytes (BOM skipped, characters not bytes).
void require_located(std::string_view bytes, const std::vector<Diagnostic>& diagnostics);

// Every output format renders `reports` as valid UTF-8, and the JSON formats as valid JSON.
void require_renderable(const std::vector<FileReport>& reports);

}  // namespace armlint::fuzz
