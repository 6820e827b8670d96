// What the shell completion scripts complete, read once from the commands and options so
// that every shell offers exactly what --help lists: each option's value is a fixed set of
// words (its `a|b|c` syntax, the output formats, the rule codes), names read from the file on
// the command line (`--clip`: `armlint sample FILE --list clips`), files, folders, or nothing
// (a number, a time): only options whose value is a path complete file names.
#pragma once

#include <string>
#include <vector>

#include "cli/parser.hpp"

namespace armlint::cli {

enum class CompletedKind { nothing, words, files, folders, names };

struct CompletedValue {
    CompletedKind kind = CompletedKind::nothing;
    std::vector<std::string> words;  // kind words
    std::string names;               // kind names: clips, joints or states (for sample --list)
    bool list = false;               // comma-separated: the item after the last comma completes
};

struct CompletedOption {
    std::vector<std::string> names;  // "-j", "--jobs"
    std::string description;         // one line
    bool takes_value = false;
    bool repeatable = false;
    CompletedValue value;
};

struct CompletedCommand {
    std::string name;
    std::string description;
    std::vector<CompletedOption> options;  // without --help
    bool has_operands = false;
    CompletedValue operands;  // what its positional arguments complete to
    // Every option name that takes a value: the word after it is no operand.
    std::vector<std::string> value_options;
};

// The visible ones of `commands`, in --help order.
std::vector<CompletedCommand> completed_commands(const std::vector<CommandFacts>& commands);

// The shells `armlint completion` writes a script for.
inline constexpr const char* kShells[] = {"bash", "zsh", "fish"};

std::string bash_completion(const std::vector<CompletedCommand>& commands);
std::string zsh_completion(const std::vector<CompletedCommand>& commands);
std::string fish_completion(const std::vector<CompletedCommand>& commands);

}  // namespace armlint::cli
