#include "cli/completion_model.hpp"

#include "armlint/report.hpp"
#include "armlint/rules.hpp"
#include "cli/usage.hpp"

namespace armlint::cli {

namespace {

std::vector<std::string> rule_words() {
    std::vector<std::string> words;
    for (const Rule& r : all_rules()) {
        words.emplace_back(r.code);
        words.emplace_back(r.name);
    }
    return words;
}

std::vector<std::string> split_bars(const std::string& syntax) {
    std::vector<std::string> words;
    for (std::size_t from = 0; from <= syntax.size();) {
        const std::size_t bar = std::min(syntax.find('|', from), syntax.size());
        words.push_back(syntax.substr(from, bar - from));
        from = bar + 1;
    }
    return words;
}

// What the value of `opt` completes to, from its syntax (`--help` shows the same).
CompletedValue option_value(const OptionFacts& opt) {
    CompletedValue value;
    value.list = opt.comma_separated;
    const std::string& syntax = opt.syntax;
    const std::string name = opt.long_names.empty() ? "" : opt.long_names.front();
    if (name == "clip" || name == "joint" || name == "state") {
        value.kind = CompletedKind::names;
        value.names = name + "s";
    } else if (syntax.starts_with("CODE")) {
        value.kind = CompletedKind::words;
        value.words = rule_words();
    } else if (syntax.starts_with("FORMAT")) {
        value.kind = CompletedKind::words;
        for (const OutputFormat& f : output_formats())
            value.words.emplace_back(f.name);
    } else if (syntax.find('|') != std::string::npos) {
        value.kind = CompletedKind::words;
        value.words = split_bars(syntax);
    } else if (syntax == "DIR") {
        value.kind = CompletedKind::folders;
    } else if (syntax == "PATH" || name == "stdin-filename") {
        value.kind = CompletedKind::files;
    }
    return value;
}

// What the positional arguments of `cmd` complete to.
CompletedValue operand_value(const std::vector<CommandFacts>& commands, const CommandFacts& cmd) {
    CompletedValue value;
    const std::string& name = cmd.name;
    if (name == "explain") {
        value.kind = CompletedKind::words;
        value.words = rule_words();
    } else if (name == "help") {
        value.kind = CompletedKind::words;
        for (const CommandFacts* sub : visible_commands(commands))
            value.words.push_back(sub->name);
    } else if (name == "completion") {
        value.kind = CompletedKind::words;
        value.words.assign(std::begin(kShells), std::end(kShells));
    } else {
        value.kind = CompletedKind::files;
    }
    return value;
}

std::string one_line(const std::string& text) {
    std::string out;
    for (char c : text)
        out += c == '\n' ? ' ' : c;
    return out;
}

}  // namespace

std::vector<CompletedCommand> completed_commands(const std::vector<CommandFacts>& all) {
    std::vector<CompletedCommand> commands;
    for (const CommandFacts* cmd : visible_commands(all)) {
        CompletedCommand command;
        command.name = cmd->name;
        command.description = one_line(cmd->description);
        for (const OptionFacts& opt : cmd->options) {
            if (opt.positional) {
                command.has_operands = true;
                continue;
            }
            CompletedOption option;
            for (const std::string& s : opt.short_names)
                option.names.push_back("-" + s);
            for (const std::string& l : opt.long_names)
                option.names.push_back("--" + l);
            if (option.names == std::vector<std::string>{"-h", "--help"}) continue;
            option.description = one_line(opt.description);
            option.takes_value = opt.expected_max != 0;
            option.repeatable = option.takes_value && opt.expected_max > 1;
            if (option.takes_value) {
                option.value = option_value(opt);
                command.value_options.insert(command.value_options.end(), option.names.begin(),
                                             option.names.end());
            }
            command.options.push_back(std::move(option));
        }
        if (command.has_operands) command.operands = operand_value(all, *cmd);
        commands.push_back(std::move(command));
    }
    return commands;
}

}  // namespace armlint::cli
