// The checker on arbitrary bytes: any file kind check_file knows, any chunk size (both taken
// from the input), every invariant of invariants.hpp.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "check_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace armlint;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::uint32_t h = fuzz::input_hash(bytes);
    constexpr FileKind kKinds[] = {FileKind::armature, FileKind::block_model,
                                   FileKind::state_machine};
    const FileKind kind = kKinds[(h >> 16) % std::size(kKinds)];
    fuzz::check_everywhere(bytes, kind, 1 + h % 4096);
    return 0;
}
