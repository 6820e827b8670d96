// `armlint man`: the man page armlint.1, in roff, made from the same tables as --help
// (the commands and options) and `armlint rules` (the rule table). The build runs it, so
// the installed page always matches the binary.
#include <fmt/format.h>

#include "armlint/rules.hpp"
#include "armlint/version.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace armlint::cli {

namespace {

// Text for roff: backslashes and hyphens escaped, and no line that starts with a control
// character ('.' or '\'').
std::string roff(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '\\') {
            out += "\\e";
        } else if (c == '-') {
            out += "\\-";
        } else {
            out += c;
        }
        if (c == '\n') out += "\\&";
    }
    if (out.starts_with('.') || out.starts_with('\'')) out.insert(0, "\\&");
    return out;
}

std::string joined_option_names(const OptionFacts& opt) {
    if (opt.positional) return "";
    std::string names;
    for (const std::string& s : opt.short_names)
        names += (names.empty() ? "" : ", ") + ("-" + s);
    for (const std::string& l : opt.long_names)
        names += (names.empty() ? "" : ", ") + ("--" + l);
    return names;
}

std::string command_section(const CommandFacts& cmd) {
    std::string out = fmt::format(".SS \"armlint {}\"\n{}\n", cmd.name, roff(cmd.description));
    for (const OptionFacts& opt : cmd.options) {
        const std::string names = joined_option_names(opt);
        if (names == "-h, --help") continue;
        // A positional is its name (`PATH...`); an option its names and the syntax of its value.
        std::string head;
        if (opt.positional) {
            const bool many = opt.syntax == "...";
            head = "\\fI" + roff(opt.name) + (many ? "..." : "") + "\\fR";
        } else {
            head = "\\fB" + roff(names) + "\\fR";
            if (opt.expected_max != 0 && !opt.syntax.empty()) {
                head += " \\fI" + roff(opt.syntax) + "\\fR";
            }
        }
        out += fmt::format(".TP\n{}\n{}\n", head, roff(opt.description));
    }
    return out;
}

std::string rules_section() {
    std::string out = ".SH RULES\n";
    for (const Rule& r : all_rules()) {
        out += fmt::format(".TP\n\\fB{}\\fR {} ({})\n{}\n", r.code, roff(r.name),
                           severity_name(r.severity), roff(r.summary));
    }
    return out + "'armlint explain CODE' prints the full text of a rule.\n";
}

std::string man_page(const std::vector<CommandFacts>& commands) {
    std::string out =
        fmt::format(".TH ARMLINT 1 \"\" \"armlint {}\" \"User Commands\"\n", kVersion);
    out += ".SH NAME\narmlint \\- " + roff(kSummary) + "\n";
    out += ".SH SYNOPSIS\n\\fBarmlint\\fR \\fICOMMAND\\fR [\\fIOPTIONS\\fR] [\\fIARGUMENTS\\fR]\n";
    out +=
        ".SH DESCRIPTION\n"
        "armlint checks Minecraft Forge 1.12.2 Animation API armature files against the "
        "documented grammar and against what Forge actually does with them, and evaluates "
        "clips exactly as Forge does.\n";
    out += ".SH COMMANDS\n";
    for (const CommandFacts* cmd : visible_commands(commands))
        out += command_section(*cmd);
    out += rules_section();
    out +=
        ".SH EXIT STATUS\n"
        ".TP\n0\nNo errors (warnings and infos allowed), or --exit-zero.\n"
        ".TP\n1\nAt least one error, or a gate: --fail-on warning, --max-warnings.\n"
        ".TP\n2\nA usage error, or a path that cannot be read.\n";
    out +=
        ".SH ENVIRONMENT\n"
        ".TP\nFORCE_COLOR, CLICOLOR_FORCE\nColour even when the output is not a terminal.\n"
        ".TP\nNO_COLOR\nNo colour (unless forced).\n"
        ".TP\nTERM\nNo colour when it is \\fBdumb\\fR.\n"
        ".TP\nCOLUMNS\nThe width of \\fBarmlint sample\\fR tables.\n";
    out +=
        ".SH FILES\n"
        ".TP\narmlint.toml, .armlint.toml\nThe configuration, found from the checked paths' "
        "folder upwards to the repository root.\n";
    return out;
}

}  // namespace

Runner add_man_command(Parser& parser) {
    parser.add_command("man", "Print the man page armlint.1 (roff; read it with man -l -)");
    return [&parser](const CommandLine&) {
        write_stdout(man_page(parser.commands()));
        return kExitClean;
    };
}

}  // namespace armlint::cli
