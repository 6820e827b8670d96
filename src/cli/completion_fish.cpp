// `armlint completion fish`: one `complete` line per option, conditioned on the command word.
#include <fmt/format.h>

#include "cli/completion_model.hpp"

namespace armlint::cli {

namespace {

// `text` inside fish's single quotes.
std::string single_quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'' || c == '\\') out += '\\';
        out += c;
    }
    return out + "'";
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words)
        out += (out.empty() ? "" : " ") + w;
    return out;
}

// The flags of `complete` that give a value's candidates (after -r, which says there is one).
std::string candidates(const CompletedValue& value, const std::string& takes) {
    switch (value.kind) {
        case CompletedKind::words:
            return value.list
                       ? " -f -a " + single_quoted("(__armlint_words " + joined(value.words) + ")")
                       : " -f -a " + single_quoted(joined(value.words));
        case CompletedKind::names:
            return " -f -a " +
                   single_quoted(fmt::format("(__armlint_names {} {} {})",
                                             value.list ? "list" : "one", value.names, takes));
        case CompletedKind::files:
            return " -F";
        case CompletedKind::folders:
            return " -f -a '(__fish_complete_directories)'";
        case CompletedKind::nothing:
            break;
    }
    return " -f";
}

std::string command_lines(const CompletedCommand& cmd) {
    const std::string takes = joined(cmd.value_options);
    const std::string head =
        "complete -c armlint -n " + single_quoted("__armlint_command " + cmd.name);
    std::string out = "\n# armlint " + cmd.name + "\n";
    for (const CompletedOption& opt : cmd.options) {
        std::string line = head;
        for (const std::string& name : opt.names)
            line += (name.starts_with("--") ? " -l " : " -s ") +
                    name.substr(name.find_first_not_of('-'));
        line += opt.takes_value ? " -r" + candidates(opt.value, takes) : "";
        out += line + " -d " + single_quoted(opt.description) + "\n";
    }
    if (cmd.has_operands) {
        out += head + candidates(cmd.operands, takes) + "\n";
    }
    return out;
}

}  // namespace

std::string fish_completion(const std::vector<CompletedCommand>& commands) {
    std::string lines;
    for (const CompletedCommand& cmd : commands) {
        lines += "complete -c armlint -n __armlint_no_command -f -a " + single_quoted(cmd.name) +
                 " -d " + single_quoted(cmd.description) + "\n";
    }
    for (const CompletedCommand& cmd : commands)
        lines += command_lines(cmd);
    return fmt::format(
        R"SH(# fish completion for armlint (made by `armlint completion fish`)

function __armlint_no_command
    test (count (commandline -opc)) -eq 1
end

# True when the command (the word after armlint) is $argv[1].
function __armlint_command
    set -l words (commandline -opc)
    test (count $words) -ge 2; and test "$words[2]" = $argv[1]
end

# The words of $argv, after what the current token holds up to its last comma (a list).
function __armlint_words
    set -l token (commandline -ct)
    set -l pre (string match -r -- '^.*,' "$token")
    for word in $argv
        echo "$pre$word"
    end
end

# The first operand after the command (the file), skipping options and the values of the
# options in $argv.
function __armlint_operand
    set -l words (commandline -opc)
    set -l skip 0
    for word in $words[3..-1]
        if test $skip -eq 1
            set skip 0
        else if contains -- $word $argv
            set skip 1
        else if not string match -q -- '-*' $word
            echo $word
            return
        end
    end
end

# The clips, joints or states ($argv[2]) of the file on the line, from `armlint sample FILE
# --list`; with $argv[1] = list, after the items before the last comma.
function __armlint_names
    set -l file (__armlint_operand $argv[3..-1])
    test -n "$file"; or return
    set -l armlint (commandline -opc)[1]
    set -l token (commandline -ct)
    set -l pre
    test $argv[1] = list; and set pre (string match -r -- '^.*,' "$token")
    for name in ($armlint sample $file --list $argv[2] 2>/dev/null)
        echo "$pre$name"
    end
end

complete -c armlint -f
complete -c armlint -n __armlint_no_command -l help -d 'Print the help'
complete -c armlint -n __armlint_no_command -l version -d 'Print the version'
{})SH",
        lines);
}

}  // namespace armlint::cli
