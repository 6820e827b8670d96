// fuzz_pack's folder layout: the input's NUL-separated pieces are, in this order, the files
// below. The armatures pair with the models of the same name (Forge's `armatures/` <->
// `models/`), and the models may name `fuzz:block/parent` as their parent.
#pragma once

#include <string_view>

namespace armlint::fuzz {

inline constexpr std::string_view kPackFiles[] = {
    "assets/fuzz/armatures/block/a.json",   "assets/fuzz/models/block/a.json",
    "assets/fuzz/armatures/block/b.json",   "assets/fuzz/models/block/b.json",
    "assets/fuzz/models/block/parent.json", "assets/fuzz/asms/block/a.json",
};

// Calls `write(path, text)` for each piece of `bytes`, at most one per file of kPackFiles.
template <typename Write>
void for_each_pack_file(std::string_view bytes, Write write) {
    for (std::string_view path : kPackFiles) {
        const std::size_t end = bytes.find('\0');
        write(path, bytes.substr(0, end));
        if (end == std::string_view::npos) return;
        bytes.remove_prefix(end + 1);
    }
}

}  // namespace armlint::fuzz
