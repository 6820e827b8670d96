// `armlint completion bash|zsh|fish`: shell completion scripts made from the commands
// and options (completion_model.hpp), so they offer exactly what --help lists. The build runs
// it and installs the output.
#include <memory>

#include "cli/commands.hpp"
#include "cli/completion_model.hpp"

namespace armlint::cli {

Runner add_completion_command(Parser& parser) {
    auto shell = std::make_shared<std::string>();
    Command cmd = parser.add_command(
        "completion",
        "Print the shell completion script for bash, zsh or fish (e.g. source <(armlint "
        "completion bash))");
    const std::vector<std::string> shells(std::begin(kShells), std::end(kShells));
    std::string syntax;
    for (const std::string& s : shells)
        syntax += (syntax.empty() ? "" : "|") + s;
    cmd.option("SHELL", *shell, "The shell: " + syntax).text(syntax).required().one_of(shells);
    // `shell` is captured to outlive the parse that writes into it.
    return [&parser, shell](const CommandLine&) {
        const std::vector<CompletedCommand> commands = completed_commands(parser.commands());
        write_stdout(*shell == "zsh"    ? zsh_completion(commands)
                     : *shell == "fish" ? fish_completion(commands)
                                        : bash_completion(commands));
        return kExitClean;
    };
}

}  // namespace armlint::cli
