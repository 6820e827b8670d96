// The command line's parser, as the subcommands see it. CLI11 is a header-only library whose
// headers define eight validators (with their std::function and std::string allocations) in
// every file that includes them, all constructed before `main`: it is included by parser.cpp
// alone, and everything else reaches it through these classes and plain descriptions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace armlint::cli {

// A check of an option's value: the empty string when it is good, else why not. `name` is what
// CLI11 calls the check in its messages.
struct ValueCheck {
    std::function<std::string(std::string&)> check;
    std::string name;
};

// One option or positional of a command as --help, the man page and the completion scripts
// describe it.
struct OptionFacts {
    std::string name;                      // CLI11's: "PATH" for a positional
    std::vector<std::string> short_names;  // "j"
    std::vector<std::string> long_names;   // "jobs"
    std::string description;
    std::string syntax;  // its value's syntax as --help shows it: "N", "auto|always|never"
    bool positional = false;
    int expected_max = 0;  // values per occurrence at most: 0 for a flag
    bool comma_separated = false;
};

struct CommandFacts {
    std::string name;
    std::string description;
    bool visible = true;               // hidden commands are never listed nor suggested
    std::vector<OptionFacts> options;  // in the order they were added, -h,--help first
};

// An option being defined: each call sets one property and returns the option.
class OptionRef {
  public:
    explicit OptionRef(CLI::Option* option) : option_(option) {}
    OptionRef& text(const std::string& syntax);  // the value's syntax in --help
    OptionRef& required();
    OptionRef& one_value_each();   // the next word is never a second value
    OptionRef& comma_separated();  // `--select A,B`
    OptionRef& one_of(std::initializer_list<const char*> words);
    OptionRef& one_of(const std::vector<std::string>& words);
    OptionRef& in_range(int lowest, int highest);
    OptionRef& in_range(unsigned lowest, unsigned highest);
    OptionRef& in_range(std::size_t lowest, std::size_t highest);
    OptionRef& existing_directory();
    OptionRef& check(ValueCheck check);

  private:
    CLI::Option* option_;
};

// One subcommand: its options while it is defined, what was given once parsed.
class Command {
  public:
    explicit Command(CLI::App* app) : app_(app) {}
    OptionRef option(const std::string& names, std::string& value, const std::string& about);
    OptionRef option(const std::string& names, std::vector<std::string>& values,
                     const std::string& about);
    OptionRef option(const std::string& names, int& value, const std::string& about);
    OptionRef option(const std::string& names, unsigned& value, const std::string& about);
    OptionRef option(const std::string& names, std::size_t& value, const std::string& about);
    OptionRef option(const std::string& names, std::int64_t& value, const std::string& about);
    OptionRef option(const std::string& names, std::optional<long long>& value,
                     const std::string& about);
    void flag(const std::string& names, bool& value, const std::string& about);
    // A new description for an option defined before (`help`'s COMMAND, once all are known).
    void describe(const std::string& option_name, const std::string& about);

    CommandFacts facts() const;
    // The options the parse met, by their first long name ("--select"), positionals by their
    // name ("PATH").
    std::vector<std::string> given() const;
    // The words of the command line the parse left over (after an ExtrasError).
    std::vector<std::string> remaining() const;
    const std::string& name() const;

  private:
    CLI::App* app_;
};

// What a parse did: printed help or the version (`exit_status`), failed (`error`), or selected
// the command to run.
struct ParseOutcome {
    std::optional<int> exit_status;
    bool failed = false;            // a usage error
    std::string error;              // CLI11's message of it
    bool unexpected_words = false;  // the error is about words no option or positional took
};

class Parser {
  public:
    // armlint itself: its summary, --version, and exactly one command.
    Parser(const std::string& description, const std::string& version);
    ~Parser();
    Parser(const Parser&) = delete;
    Parser& operator=(const Parser&) = delete;

    Command add_command(const std::string& name, const std::string& description);
    // Every command added, hidden ones included, in the order they were added.
    std::vector<CommandFacts> commands() const;
    ParseOutcome parse(int argc, char** argv);
    // The commands the parse selected (one, or none after an error before it).
    std::vector<Command> selected() const;
    // `armlint --help` and `armlint COMMAND --help`.
    std::string help() const;
    std::string command_help(const std::string& name) const;
    // The command called `name`; nullopt when none was added.
    std::optional<Command> find(const std::string& name) const;

  private:
    std::unique_ptr<CLI::App> app_;
};

}  // namespace armlint::cli
