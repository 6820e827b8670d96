// The checker on one in-memory file, at several chunk sizes, with every invariant asserted:
// shared by fuzz_check (any kind) and fuzz_asm (the ASM kind).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "armlint/facts.hpp"

namespace armlint::fuzz {

// A hash of the input (FNV-1a): the targets take their parameters from it, so that the whole
// input stays a file (seeds are real files; every mutation is a mutation of the file).
std::uint32_t input_hash(std::string_view bytes);

// Checks `bytes` as a `kind` file at the default chunk size, at `chunk_size` and at one byte a
// time: the diagnostics and counts must agree, and the located diagnostics of the first run
// must pass require_located and require_renderable.
void check_everywhere(std::string_view bytes, FileKind kind, std::size_t chunk_size);

}  // namespace armlint::fuzz
