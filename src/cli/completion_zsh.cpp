// `armlint completion zsh`: a #compdef function built on _arguments, one spec per option.
#include <fmt/format.h>

#include "cli/completion_model.hpp"

namespace armlint::cli {

namespace {

// `text` inside single quotes.
std::string single_quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// An _arguments description: brackets and colons would end it.
std::string described(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '[' || c == ']' || c == ':' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

std::string joined(const std::vector<std::string>& words, const char* separator = " ") {
    std::string out;
    for (const std::string& w : words)
        out += (out.empty() ? "" : separator) + w;
    return out;
}

// The _arguments action of a value (after `:message:`).
std::string action(const CompletedValue& value, const std::string& takes) {
    switch (value.kind) {
        // In braces: _arguments runs the text as it is, without adding compadd's options.
        case CompletedKind::words:
            return value.list ? "{_armlint_words list " + joined(value.words) + "}"
                              : "(" + joined(value.words) + ")";
        case CompletedKind::names:
            return fmt::format("{{_armlint_names {} {} {}}}", value.list ? "list" : "one",
                               value.names, takes);
        case CompletedKind::files:
            return "_files";
        case CompletedKind::folders:
            return "_files -/";
        case CompletedKind::nothing:
            break;
    }
    return " ";  // a message, and nothing to complete
}

std::string command_case(const CompletedCommand& cmd) {
    const std::string takes = joined(cmd.value_options, ",");
    std::string specs;
    for (const CompletedOption& opt : cmd.options) {
        for (const std::string& name : opt.names) {
            std::string spec = (opt.repeatable ? "*" : "") + name;
            if (opt.takes_value) spec += name.starts_with("--") ? "=" : "+";
            spec += "[" + described(opt.description) + "]";
            if (opt.takes_value) spec += ":value:" + action(opt.value, takes);
            specs += " \\\n                " + single_quoted(spec);
        }
    }
    if (cmd.has_operands) {
        specs +=
            " \\\n                " + single_quoted("*:argument:" + action(cmd.operands, takes));
    }
    return fmt::format("        ({})\n            _arguments -S{}\n            ;;\n", cmd.name,
                       specs);
}

}  // namespace

std::string zsh_completion(const std::vector<CompletedCommand>& commands) {
    std::string described_commands, cases;
    for (const CompletedCommand& cmd : commands) {
        described_commands += "        " + single_quoted(cmd.name + ":" + cmd.description) + "\n";
        cases += command_case(cmd);
    }
    return fmt::format(
        R"SH(#compdef armlint
# zsh completion for armlint (made by `armlint completion zsh`)

# The words after $1 (list: the item after the last comma completes).
_armlint_words() {{
    [[ $1 == list ]] && compset -P '*,'
    compadd -- "${{@[2,-1]}}"
}}

# The first operand after the command (the file), skipping options and the values of the
# options in $1 (comma-separated).
_armlint_operand() {{
    local -a takes
    takes=(${{(s:,:)1}})
    local i=2
    while (( i < CURRENT )); do
        if (( ${{takes[(Ie)$words[i]]}} )); then
            (( i += 2 ))
            continue
        fi
        if [[ $words[i] != -* ]]; then
            print -r -- "$words[i]"
            return
        fi
        (( i++ ))
    done
}}

# The clips, joints or states ($2) of the file on the line, from `armlint sample FILE --list`.
_armlint_names() {{
    local file
    file=$(_armlint_operand "$3")
    [[ -n $file ]] || return 1
    file=${{(Q)file}}
    [[ $file == '~/'* ]] && file=$HOME/${{file#'~/'}}
    local -a names
    names=("${{(@f)$("$_armlint_command" sample "$file" --list "$2" 2>/dev/null)}}")
    names=(${{names:#}})
    [[ $1 == list ]] && compset -P '*,'
    compadd -a names
}}

_armlint() {{
    local -a commands
    commands=(
{}    )
    if (( CURRENT == 2 )); then
        if [[ $PREFIX == -* ]]; then
            compadd -- --help --version
        else
            _describe -t commands 'armlint command' commands
        fi
        return
    fi
    local _armlint_command=$words[1]
    [[ $_armlint_command == '~/'* ]] && _armlint_command=$HOME/${{_armlint_command#'~/'}}
    local command=$words[2]
    shift words
    (( CURRENT-- ))
    case $command in
{}    esac
}}

# Autoloaded from $fpath it completes; sourced (source <(armlint completion zsh)) it registers.
if [[ $funcstack[1] == _armlint ]]; then
    _armlint "$@"
else
    compdef _armlint armlint
fi
)SH",
        described_commands, cases);
}

}  // namespace armlint::cli
