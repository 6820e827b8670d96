// Input and output of the picture commands (`plot`, `preview`): the checked armature and the
// file or standard output the picture goes to.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "armlint/armature.hpp"
#include "cli/parser.hpp"
#include "core/name_list.hpp"

namespace armlint::cli {

// The armature of `path` as the checker builds it. A file with errors is refused as `armlint
// sample` refuses it: its diagnostics on standard error, and `exit_status` set to 1 (2 when it
// cannot be read). The one place these commands call the checker.
// What a picture command reads of a pipe or a jar member at most (a file on disk is streamed).
inline constexpr std::uint64_t kMaxPictureInput = 256ull << 20;

std::optional<Armature> load_checked_armature(const std::string& path, int& exit_status);

// `--format` when given, else "html" for an -o path ending in .html or .htm (in any case), else
// "svg".
std::string picture_format(const std::string& format, const std::string& output_path);

// --format svg|html and -o PATH, the same for every picture command.
void add_picture_output_options(Command& cmd, std::string& format, std::string& output);

// Writes `text` to `output_path`, or to standard output when it is empty. Returns the exit
// status: 0, or 2 with a message when the file cannot be written.
int write_picture(const std::string& output_path, const std::string& text);

void print_note(const std::string& message);

}  // namespace armlint::cli
