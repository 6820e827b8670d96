// Helping a user who typed something armlint does not understand: the nearest command or option
// (`did you mean 'check'?`), and list options that take their values in one way everywhere.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/parser.hpp"

namespace armlint::cli {

// A list option: comma-separated values, and the option may be repeated (`--select V401,C301`
// or `--select V401 --select C301`). One value per occurrence, so that the word after it is
// never taken for a second value: `--select V401 C301 .` leaves `C301` to the positionals.
OptionRef add_list_option(Command& cmd, const std::string& name, std::vector<std::string>& values,
                          const std::string& syntax, const std::string& description);

// --max-warnings: a non-negative integer, as in the configuration.
ValueCheck non_negative_integer();

// Before anything runs: an unknown command or a misplaced option as the first word is a usage
// error with the nearest command or option suggested. Returns the exit status when it printed
// such an error.
std::optional<int> reject_unknown_command(const std::vector<CommandFacts>& commands,
                                          const std::vector<std::string>& args);

// For a word that is not a command: prints `unknown command 'chek'; did you mean 'check'?` and
// returns true; false (nothing printed) when `word` is a command.
bool reject_command_word(const std::vector<CommandFacts>& commands, const std::string& word);

// The command called `name`, hidden ones included; nullptr when there is none.
const CommandFacts* find_command(const std::vector<CommandFacts>& commands,
                                 const std::string& name);

// The visible commands (hidden ones have no group), in the order they were added.
std::vector<const CommandFacts*> visible_commands(const std::vector<CommandFacts>& commands);

// What to add to CLI11's "The following argument was not expected" for `cmd`: the nearest option
// for an unknown option, the comma form for a second value given to a list option.
std::string extras_hint(const CommandFacts& cmd, const std::vector<std::string>& args,
                        const std::vector<std::string>& extras);

// `check` paths that do not exist but name rules (`--select E507 C301 .`) are a usage error
// that shows the list syntax, not an unreadable path. False (and the message) then.
bool paths_are_not_rule_codes(const Command& cmd, const std::vector<std::string>& args,
                              const std::vector<std::string>& paths);

}  // namespace armlint::cli
