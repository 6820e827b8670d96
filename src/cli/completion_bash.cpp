// `armlint completion bash`. Words are offered by comparing prefixes in the script, never with
// `compgen -W`, which would expand a `$(...)` in a clip name read from a file.
#include <fmt/format.h>

#include "cli/completion_model.hpp"

namespace armlint::cli {

namespace {

// Words one a line, as a bash $'...' string.
std::string word_lines(const std::vector<std::string>& words) {
    std::string out = "$'";
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) out += "\\n";
        for (char c : words[i])
            out += c == '\'' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    }
    return out + "'";
}

std::string joined(const std::vector<std::string>& words, const char* separator) {
    std::string out;
    for (const std::string& w : words)
        out += (out.empty() ? "" : separator) + w;
    return out;
}

// The command that sets COMPREPLY for `value`; `takes` names the command's value options.
std::string reply(const CompletedValue& value, const std::string& takes) {
    const char* list = value.list ? "list" : "one";
    switch (value.kind) {
        case CompletedKind::words:
            return fmt::format("_armlint_reply {} {}", list, word_lines(value.words));
        case CompletedKind::names:
            return fmt::format("_armlint_names {} {} '{}'", list, value.names, takes);
        case CompletedKind::files:
            return "COMPREPLY=($(compgen -f -- \"$cur\"))";
        case CompletedKind::folders:
            return "COMPREPLY=($(compgen -d -- \"$cur\"))";
        case CompletedKind::nothing:
            break;
    }
    return "COMPREPLY=()";
}

std::string command_case(const CompletedCommand& cmd) {
    const std::string takes = joined(cmd.value_options, " ");
    std::string values;
    std::vector<std::string> options;
    for (const CompletedOption& opt : cmd.options) {
        options.insert(options.end(), opt.names.begin(), opt.names.end());
        if (!opt.takes_value) continue;
        values += fmt::format("                {}) {}; return ;;\n", joined(opt.names, "|"),
                              reply(opt.value, takes));
    }
    const std::string operands = cmd.has_operands ? reply(cmd.operands, takes) : "COMPREPLY=()";
    return fmt::format(
        "        {})\n"
        "            case \"$prev\" in\n{}"
        "            esac\n"
        "            if [[ $cur == -* ]]; then\n"
        "                _armlint_reply one {}\n"
        "            else\n"
        "                {}\n"
        "            fi\n"
        "            ;;\n",
        cmd.name, values, word_lines(options), operands);
}

}  // namespace

std::string bash_completion(const std::vector<CompletedCommand>& commands) {
    std::vector<std::string> names;
    std::string cases;
    for (const CompletedCommand& cmd : commands) {
        names.push_back(cmd.name);
        cases += command_case(cmd);
    }
    names.insert(names.end(), {"--help", "--version"});
    return fmt::format(
        R"SH(# bash completion for armlint (made by `armlint completion bash`)

# COMPREPLY: the words of $2 (one a line) that start with $cur; with $1 = list, the item after
# the last comma of $cur completes and the items before it are kept.
_armlint_reply() {{
    local pre= word= name
    word=$cur
    if [[ $1 == list && $word == *,* ]]; then
        pre=${{word%,*}},
        word=${{word##*,}}
    fi
    COMPREPLY=()
    while IFS= read -r name; do
        [[ -n $name && $name == "$word"* ]] && COMPREPLY+=("$pre$name")
    done <<<"$2"
}}

# The first operand after the command (the file), skipping options and the values of the
# options in $1.
_armlint_operand() {{
    local i word
    for ((i = 2; i < COMP_CWORD; i++)); do
        word=${{COMP_WORDS[i]}}
        if [[ " $1 " == *" $word "* ]]; then
            ((i++))
        elif [[ $word != -* ]]; then
            printf '%s\n' "$word"
            return
        fi
    done
}}

# The clips, joints or states ($2) of the file on the line, from `armlint sample FILE --list`.
_armlint_names() {{
    local armlint=${{COMP_WORDS[0]}} file
    file=$(_armlint_operand "$3")
    COMPREPLY=()
    [[ -n $file ]] || return
    [[ $armlint == "~/"* ]] && armlint=$HOME/${{armlint#"~/"}}
    [[ $file == "~/"* ]] && file=$HOME/${{file#"~/"}}
    _armlint_reply "$1" "$("$armlint" sample "$file" --list "$2" 2>/dev/null)"
}}

_armlint() {{
    local cur=${{COMP_WORDS[COMP_CWORD]}} prev=${{COMP_WORDS[COMP_CWORD-1]}}
    if [[ $COMP_CWORD -eq 1 ]]; then
        _armlint_reply one {}
        return
    fi
    case "${{COMP_WORDS[1]}}" in
{}    esac
}}
complete -o filenames -F _armlint armlint
)SH",
        word_lines(names), cases);
}

}  // namespace armlint::cli
