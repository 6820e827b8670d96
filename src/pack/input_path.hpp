// Where a path the user gave really is. Every command resolves its paths here, so that the pack a
// file belongs to (the nearest folder above it holding assets/<ns>/) is the same whatever the
// working folder: the path is made absolute and its symbolic links are resolved. Messages keep
// the path as the user wrote it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "armlint/source.hpp"

namespace armlint {

// `path` absolute, with `.`/`..` folded and symbolic links resolved as far as the path exists
// ('/'-separated). A path that names no real file (a pipe's /dev/fd/63) is only made absolute.
std::string real_path(const std::string& path);

// "mod.jar!/assets/m/armatures/a.json", as armlint prints archive members: the archive (a file
// on disk whose name ends in .jar or .zip) and the member's name. Nothing for any other path.
struct MemberPath {
    std::string archive;  // as written
    std::string member;
};
std::optional<MemberPath> split_member_path(const std::string& path);

// The bytes of a path any command accepts: a file, an archive member (`x.jar!/member`), or a
// file that cannot seek (a named pipe, /dev/stdin, `<(...)`), which is read once into memory, at
// most `max_size` bytes. nullptr and `error` when it cannot be read.
std::unique_ptr<Source> open_input_path(const std::string& path, std::uint64_t max_size,
                                        std::string& error);

// Whether a path names something that can be read once only (a pipe, a character device).
bool is_stream_path(const std::string& path);

// real_path, or for `x.jar!/member` the archive's real path with the member: the path whose
// text holds the file's pack (`<root>assets/<ns>/...`).
std::string real_input_path(const std::string& path);

// A real path as messages show it: relative to the working folder when it is below it.
std::string shown_from_working_folder(const std::string& real);

// All the bytes of a path open_input_path accepts; nothing (and `error`) when it cannot be read.
std::optional<std::string> read_input_path(const std::string& path, std::uint64_t max_size,
                                           std::string& error);

// Whether a file or an archive member exists at the path.
bool input_path_exists(const std::string& path);

}  // namespace armlint
