// `armlint completion bash|zsh|fish`: shell completion scripts made from the CLI11 commands
// and options (completion_model.hpp), so they offer exactly what --help lists. The build runs
// it and installs the output.
#include <memory>

#include "cli/commands.hpp"
#include "cli/completion_model.hpp"

namespace armlint::cli {

Runner add_completion_command(CLI::App& app) {
    auto shell = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "completion",
        "Print the shell completion script for bash, zsh or fish (e.g. source <(armlint "
        "completion bash))");
    const std::vector<std::string> shells(std::begin(kShells), std::end(kShells));
    std::string syntax;
    for (const std::string& s : shells)
        syntax += (syntax.empty() ? "" : "|") + s;
    cmd->add_option("SHELL", *shell, "The shell: " + syntax)
        ->option_text(syntax)
        ->required()
        ->check(CLI::IsMember(shells));
    // `shell` is captured to outlive the parse that writes into it.
    return [&app, shell](const CommandLine&) {
        const std::vector<CompletedCommand> commands = completed_commands(app);
        write_stdout(*shell == "zsh"    ? zsh_completion(commands)
                     : *shell == "fish" ? fish_completion(commands)
                                        : bash_completion(commands));
        return kExitClean;
    };
}

}  // namespace armlint::cli
