// `armlint help [COMMAND]`: the same text as `armlint --help` and `armlint COMMAND --help`.
#include <memory>

#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace armlint::cli {

Runner add_help_command(CLI::App& app) {
    auto command = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("help", "Print the help of armlint, or of one command");
    cmd->add_option("COMMAND", *command, "The command: check, sample, rules, explain or schema")
        ->option_text("(optional)");
    return [&app, command] {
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

}  // namespace armlint::cli
