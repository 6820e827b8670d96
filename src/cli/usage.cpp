#include "cli/usage.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "armlint/policy.hpp"
#include "armlint/suggest.hpp"

namespace armlint::cli {

const CommandFacts* find_command(const std::vector<CommandFacts>& commands,
                                 const std::string& name) {
    for (const CommandFacts& command : commands) {
        if (command.name == name) return &command;
    }
    return nullptr;
}

std::vector<const CommandFacts*> visible_commands(const std::vector<CommandFacts>& commands) {
    std::vector<const CommandFacts*> out;
    for (const CommandFacts& command : commands) {
        if (command.visible) out.push_back(&command);
    }
    return out;
}

namespace {

// The long and short names of the options of `command` ("--select", "-j").
std::vector<std::string> option_names(const CommandFacts& command) {
    std::vector<std::string> names;
    for (const OptionFacts& opt : command.options) {
        for (const std::string& l : opt.long_names)
            names.push_back("--" + l);
        for (const std::string& s : opt.short_names)
            names.push_back("-" + s);
    }
    return names;
}

std::vector<std::string> command_names(const std::vector<CommandFacts>& commands) {
    std::vector<std::string> names;
    for (const CommandFacts* command : visible_commands(commands))
        names.push_back(command->name);
    return names;
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words)
        out += (out.empty() ? "" : ", ") + w;
    return out;
}

std::optional<std::string> nearest(const std::string& written,
                                   const std::vector<std::string>& candidates) {
    std::vector<std::string_view> views(candidates.begin(), candidates.end());
    if (auto best = closest_name(written, views)) return std::string(*best);
    return std::nullopt;
}

struct ListValue {
    std::string option;  // "--select"
    std::string value;   // the one value it took
};

// The long names of the list options of `cmd` (those add_list_option made: comma-separated).
std::vector<std::string> list_options(const CommandFacts& cmd) {
    std::vector<std::string> names;
    for (const OptionFacts& option : cmd.options) {
        if (!option.comma_separated) continue;
        for (const std::string& name : option.long_names)
            names.push_back("--" + name);
    }
    return names;
}

// The list option whose one value `word` follows in the command line `args` (`--select E507
// C301`).
std::optional<ListValue> list_option_before(const CommandFacts& cmd,
                                            const std::vector<std::string>& args,
                                            const std::string& word) {
    const std::vector<std::string> lists = list_options(cmd);
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] != word) continue;
        for (const std::string& list : lists) {
            if (args[i - 1].starts_with(list + "="))
                return ListValue{list, args[i - 1].substr(list.size() + 1)};
            if (i >= 2 && args[i - 2] == list) return ListValue{list, args[i - 1]};
        }
    }
    return std::nullopt;
}

std::string comma_form(const ListValue& list, const std::string& word) {
    return "'" + list.option + " " + list.value + "," + word + "' or '" + list.option + " " +
           list.value + " " + list.option + " " + word + "'";
}

// --help or --version, for a typo of them before any command. Only two candidates, so a looser
// bound than closest_name's is still unambiguous (`--verbose` is nearest to `--version`).
std::optional<std::string> nearest_own_option(const std::string& name) {
    const std::vector<std::string> own = {"--help", "--version"};
    if (auto best = nearest(name, own)) return best;
    std::size_t best_distance = name.size();
    std::string best;
    for (const std::string& candidate : own) {
        const std::size_t d = edit_distance(name, candidate);
        if (d < best_distance) best_distance = d, best = candidate;
    }
    if (name.size() > 2 && best_distance <= (name.size() - 1) / 2) return best;
    return std::nullopt;
}

}  // namespace

bool reject_command_word(const std::vector<CommandFacts>& all, const std::string& word) {
    const std::vector<std::string> commands = command_names(all);
    if (std::find(commands.begin(), commands.end(), word) != commands.end()) return false;
    const auto best = nearest(word, commands);
    const std::string hint =
        best ? "did you mean '" + *best + "'?" : "the commands are " + joined(commands);
    std::fprintf(stderr, "armlint: unknown command '%s'; %s\n", word.c_str(), hint.c_str());
    return true;
}

OptionRef add_list_option(Command& cmd, const std::string& name, std::vector<std::string>& values,
                          const std::string& syntax, const std::string& description) {
    return cmd.option(name, values, description + " (comma-separated; repeatable)")
        .text(syntax)
        .comma_separated()
        .one_value_each();
}

ValueCheck non_negative_integer() {
    return {[](std::string& value) -> std::string {
                const bool digits =
                    !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
                return digits ? "" : "must be a non-negative integer, not " + value;
            },
            "N"};
}

std::optional<int> reject_unknown_command(const std::vector<CommandFacts>& commands,
                                          const std::vector<std::string>& args) {
    const std::string list = joined(command_names(commands));
    if (args.empty()) {
        std::fprintf(stderr, "armlint: a command is required: %s\nRun 'armlint help' for more.\n",
                     list.c_str());
        return 2;
    }
    const std::string& word = args.front();
    if (word == "-h" || word == "--help" || word == "--version") return std::nullopt;
    if (!word.starts_with('-')) {
        // A hidden command runs, but is never suggested.
        if (find_command(commands, word) != nullptr) return std::nullopt;
        return reject_command_word(commands, word) ? std::optional<int>(2) : std::nullopt;
    }
    // An option before the command: one of a command's (`armlint --format json`), or a typo of
    // --help or --version.
    const std::string name = word.substr(0, word.find('='));
    for (const CommandFacts* sub : visible_commands(commands)) {
        const auto names = option_names(*sub);
        if (std::find(names.begin(), names.end(), name) != names.end()) {
            std::fprintf(stderr,
                         "armlint: '%s' is an option of a command; write 'armlint %s %s ...'\n",
                         name.c_str(), sub->name.c_str(), name.c_str());
            return 2;
        }
    }
    std::string message = "armlint: unknown option '" + name + "'";
    if (auto best = nearest_own_option(name)) message += "; did you mean '" + *best + "'?";
    message +=
        "\nOptions come after a command (" + list + "); 'armlint help COMMAND' lists its options.";
    std::fprintf(stderr, "%s\n", message.c_str());
    return 2;
}

std::string extras_hint(const CommandFacts& cmd, const std::vector<std::string>& args,
                        const std::vector<std::string>& extras) {
    std::string hint;
    for (const std::string& word : extras) {
        if (word.starts_with('-') && word.size() > 1) {
            const std::string name = word.substr(0, word.find('='));
            if (auto best = nearest(name, option_names(cmd))) {
                hint += "\n'" + name + "': did you mean '" + *best + "'?";
            } else {
                hint += "\n'" + name + "' is not an option of 'armlint " + cmd.name +
                        "'; 'armlint help " + cmd.name + "' lists them";
            }
        } else if (const auto list = list_option_before(cmd, args, word)) {
            hint += "\n" + list->option + " takes one value at a time: write " +
                    comma_form(*list, word);
        }
    }
    return hint;
}

bool paths_are_not_rule_codes(const Command& cmd, const std::vector<std::string>& args,
                              const std::vector<std::string>& paths) {
    std::optional<CommandFacts> facts;  // read only for a path that does not exist
    for (const std::string& path : paths) {
        std::error_code ec;
        if (path == "-" || std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
            continue;
        }
        if (!facts) facts = cmd.facts();
        // A whole code or name anywhere, or a prefix right after a list option's value.
        const auto list = list_option_before(*facts, args, path);
        const bool names_rules =
            find_rule(path) != nullptr || (list && !rules_matching(path).empty());
        if (!names_rules) continue;
        std::string message = "armlint: '" + path + "' is not a file or folder but a rule; ";
        message +=
            list ? list->option + " takes one value at a time: write " + comma_form(*list, path)
                 : "to select rules, write '--select " + path + "' (comma-separated)";
        std::fprintf(stderr, "%s\n", message.c_str());
        return false;
    }
    return true;
}

}  // namespace armlint::cli
