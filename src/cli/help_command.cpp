// `armlint help [COMMAND]`: the same text as `armlint --help` and `armlint COMMAND --help`.
#include <memory>

#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace armlint::cli {

Runner add_help_command(CLI::App& app) {
    auto command = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("help", "Print the help of armlint, or of one command");
    // The commands it names are listed by name_help_topics, once they are all added.
    cmd->add_option("COMMAND", *command, "The command")->option_text("(optional)");
    return [&app, command](const CommandLine&) {
        if (command->empty()) {
            // app.help() would print the help of the command being run: this one.
            write_stdout(
                app.get_formatter()->make_help(&app, "armlint", CLI::AppFormatMode::Normal));
            return kExitClean;
        }
        const CLI::App* sub = find_command(app, *command);
        if (sub == nullptr || sub->get_group().empty()) {
            reject_command_word(app, *command);
            return kExitUsage;
        }
        write_stdout(sub->help("armlint"));
        return kExitClean;
    };
}

void name_help_topics(CLI::App& app) {
    std::string names;
    const std::vector<const CLI::App*> commands = visible_commands(app);
    for (std::size_t i = 0; i < commands.size(); ++i) {
        names += (i == 0 ? "" : i + 1 == commands.size() ? " or " : ", ") + commands[i]->get_name();
    }
    app.get_subcommand("help")->get_option("COMMAND")->description("The command: " + names);
}

}  // namespace armlint::cli
