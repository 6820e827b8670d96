// Where `armlint check` writes its reports: `--format FORMAT[=PATH]`, repeatable. At most one
// goes to standard output; each one with a path is written to that file atomically.
#pragma once

#include <string>
#include <vector>

#include "armlint/report.hpp"

namespace armlint::cli {

struct OutputTarget {
    const OutputFormat* format = nullptr;
    std::string path;  // empty: standard output
};

// CLI11's check for one --format value: an empty string when it is FORMAT or FORMAT=PATH with a
// known format, else what is wrong.
std::string check_format_value(const std::string& value);

// The targets of the --format values (default: text to standard output). False and `error` when
// two go to standard output or two to the same file.
bool parse_outputs(const std::vector<std::string>& values, std::vector<OutputTarget>& targets,
                   std::string& error);

// Writes `text` to `path` so that a reader sees the old file or the whole new one, never a part:
// a temporary file in the same folder, flushed to disk, then renamed over `path`.
bool write_atomically(const std::string& path, const std::string& text, std::string& error);

// The accepted values for --help: "text, concise, json, sarif, github or junit".
std::string format_names();

}  // namespace armlint::cli
