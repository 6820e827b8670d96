// The subcommands of the armlint binary. Each registers its options on the parser and returns
// the function that runs it; only this layer knows about argv, files, the environment and exit
// codes.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/parser.hpp"

namespace armlint::cli {

// Exit statuses, a contract with users' scripts.
inline constexpr int kExitClean = 0;   // no errors (warnings allowed)
inline constexpr int kExitErrors = 1;  // at least one error
inline constexpr int kExitUsage = 2;   // usage error, or a path that cannot be read

// Runs a parsed command; `args` is the command line as typed (after the program's name), for
// hints that depend on the order of words.
using CommandLine = std::vector<std::string>;
using Runner = std::function<int(const CommandLine& args)>;

// What armlint is, in one line: --help and the man page's NAME.
inline constexpr std::string_view kSummary =
    "validate, lint and dry-run Minecraft Forge armature files";

Runner add_check_command(Parser& parser);
Runner add_rules_command(Parser& parser);
Runner add_explain_command(Parser& parser);
Runner add_sample_command(Parser& parser);
Runner add_schema_command(Parser& parser);
Runner add_plot_command(Parser& parser);
Runner add_preview_command(Parser& parser);
Runner add_help_command(Parser& parser);
// The build also runs these two, to make the man page and the completion scripts.
Runner add_man_command(Parser& parser);
Runner add_completion_command(Parser& parser);
Runner add_lsp_command(Parser& parser);
// After every command is added: `armlint help`'s COMMAND lists them (the list is the app's).
void name_help_topics(Parser& parser);

// "armlint: <message>" on standard error, the message made printable.
void print_error(const std::string& message);

// Writes all of `text` to standard output.
void write_stdout(const std::string& text);

}  // namespace armlint::cli
