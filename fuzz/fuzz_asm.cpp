// The checker on arbitrary bytes read as an animation state machine (FileKind::state_machine),
// with every invariant of invariants.hpp. Until the ASM kind has its own grammar, check_file
// reads such a file as an armature (and reports S011 when it looks like an ASM).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "check_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace armlint;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    fuzz::check_everywhere(bytes, FileKind::state_machine, 1 + fuzz::input_hash(bytes) % 4096);
    return 0;
}
