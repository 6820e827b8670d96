// `armlint help [COMMAND]`: the same text as `armlint --help` and `armlint COMMAND --help`.
#include <memory>

#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace armlint::cli {

Runner add_help_command(Parser& parser) {
    auto command = std::make_shared<std::string>();
    Command cmd = parser.add_command("help", "Print the help of armlint, or of one command");
    // The commands it names are listed by name_help_topics, once they are all added.
    cmd.option("COMMAND", *command, "The command").text("(optional)");
    return [&parser, command](const CommandLine&) {
        if (command->empty()) {
            write_stdout(parser.help());
            return kExitClean;
        }
        const std::vector<CommandFacts> commands = parser.commands();
        const CommandFacts* sub = find_command(commands, *command);
        if (sub == nullptr || !sub->visible) {
            reject_command_word(commands, *command);
            return kExitUsage;
        }
        write_stdout(parser.command_help(*command));
        return kExitClean;
    };
}

void name_help_topics(Parser& parser) {
    std::string names;
    const std::vector<CommandFacts> all = parser.commands();
    const std::vector<const CommandFacts*> commands = visible_commands(all);
    for (std::size_t i = 0; i < commands.size(); ++i) {
        names += (i == 0 ? "" : i + 1 == commands.size() ? " or " : ", ") + commands[i]->name;
    }
    parser.find("help")->describe("COMMAND", "The command: " + names);
}

}  // namespace armlint::cli
