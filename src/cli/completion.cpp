// `armlint completion bash` (hidden): shell completion scripts made from the CLI11 commands
// and options, so they offer exactly what --help lists. The build runs it and installs the
// output. An option whose syntax is a list of words (`auto|always|never`) completes to them.
#include <fmt/format.h>

#include <memory>

#include "armlint/report.hpp"
#include "armlint/rules.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace armlint::cli {

namespace {

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words)
        out += (out.empty() ? "" : " ") + w;
    return out;
}

// The words an option's value completes to: its `a|b|c` syntax, the output formats, or the
// rule codes and names.
std::vector<std::string> value_words(const CLI::Option& opt) {
    const std::string& syntax = opt.get_option_text();
    std::vector<std::string> words;
    if (syntax.starts_with("CODE")) {
        for (const Rule& r : all_rules()) {
            words.emplace_back(r.code);
            words.emplace_back(r.name);
        }
    } else if (syntax.starts_with("FORMAT")) {
        for (const OutputFormat& f : output_formats())
            words.emplace_back(f.name);
    } else if (syntax.find('|') != std::string::npos) {
        for (std::size_t from = 0; from <= syntax.size();) {
            const std::size_t bar = std::min(syntax.find('|', from), syntax.size());
            words.push_back(syntax.substr(from, bar - from));
            from = bar + 1;
        }
    }
    return words;
}

// One `case` branch per command: option values after an option, else the options.
std::string command_case(const CLI::App& cmd, const std::vector<std::string>& arguments) {
    std::vector<std::string> options;
    std::string values;
    for (const CLI::Option* opt : cmd.get_options()) {
        if (opt->get_positional()) continue;
        for (const std::string& l : opt->get_lnames())
            options.push_back("--" + l);
        for (const std::string& s : opt->get_snames())
            options.push_back("-" + s);
        if (opt->get_expected_max() == 0) continue;  // a flag: no value to complete
        const std::vector<std::string> words = value_words(*opt);
        const std::string reply =
            words.empty() ? "COMPREPLY=($(compgen -f -- \"$cur\"))"
                          : "COMPREPLY=($(compgen -W \"" + join(words) + "\" -- \"$cur\"))";
        for (const std::string& l : opt->get_lnames())
            values += fmt::format("                --{}) {}; return ;;\n", l, reply);
    }
    const std::string rest =
        arguments.empty() ? "COMPREPLY=($(compgen -f -- \"$cur\"))"
                          : "COMPREPLY=($(compgen -W \"" + join(arguments) + "\" -- \"$cur\"))";
    return fmt::format(
        "        {})\n"
        "            case \"$prev\" in\n{}"
        "            esac\n"
        "            if [[ $cur == -* ]]; then\n"
        "                COMPREPLY=($(compgen -W \"{}\" -- \"$cur\"))\n"
        "            else\n"
        "                {}\n"
        "            fi\n"
        "            ;;\n",
        cmd.get_name(), values, join(options), rest);
}

std::string bash_script(const CLI::App& app) {
    std::vector<std::string> commands, rules;
    for (const CLI::App* cmd : visible_commands(app))
        commands.push_back(cmd->get_name());
    for (const Rule& r : all_rules()) {
        rules.emplace_back(r.code);
        rules.emplace_back(r.name);
    }
    std::string cases;
    for (const CLI::App* cmd : visible_commands(app)) {
        const std::string& name = cmd->get_name();
        cases += command_case(*cmd, name == "explain" ? rules
                                    : name == "help"  ? commands
                                                      : std::vector<std::string>{});
    }
    return fmt::format(
        "# bash completion for armlint (made by `armlint completion bash`)\n"
        "_armlint() {{\n"
        "    local cur=\"${{COMP_WORDS[COMP_CWORD]}}\" prev=\"${{COMP_WORDS[COMP_CWORD-1]}}\"\n"
        "    if [[ $COMP_CWORD -eq 1 ]]; then\n"
        "        COMPREPLY=($(compgen -W \"{} --help --version\" -- \"$cur\"))\n"
        "        return\n"
        "    fi\n"
        "    case \"${{COMP_WORDS[1]}}\" in\n{}"
        "    esac\n"
        "}}\n"
        "complete -o filenames -F _armlint armlint\n",
        join(commands), cases);
}

}  // namespace

Runner add_completion_command(CLI::App& app) {
    auto shell = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("completion", "Print a shell completion script");
    cmd->group("");
    // Only bash for now: a zsh script needs its own generator to be right, and a test shell.
    cmd->add_option("SHELL", *shell, "bash")->required()->check(CLI::IsMember({"bash"}));
    // `shell` is captured to outlive the parse that writes into it.
    return [&app, shell] {
        write_stdout(bash_script(app));
        return kExitClean;
    };
}

}  // namespace armlint::cli
