// `armlint rules` and `armlint explain CODE`: the rule table, for people.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "armlint/rules.hpp"
#include "cli/commands.hpp"

namespace armlint::cli {

namespace {
// Markdown pipes inside a table cell must be escaped.
std::string cell(std::string_view text) {
    std::string out;
    for (char c : text)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string rules_table(const std::string& format) {
    std::string out;
    if (format == "markdown") {
        out += "| code | name | severity | summary |\n|---|---|---|---|\n";
        for (const Rule& r : all_rules()) {
            out += fmt::format("| {} | `{}` | {} | {} |\n", r.code, r.name,
                               severity_name(r.severity), cell(r.summary));
        }
        return out;
    }
    for (const Rule& r : all_rules()) {
        out += fmt::format("{}  {:<26} {:<8} {}\n", r.code, r.name, severity_name(r.severity),
                           r.summary);
    }
    return out;
}
}  // namespace

Runner add_rules_command(CLI::App& app) {
    auto format = std::make_shared<std::string>("text");
    CLI::App* cmd =
        app.add_subcommand("rules", "List every rule: code, name, default severity and summary");
    cmd->add_option("--format", *format, "Output format")
        ->check(CLI::IsMember({"text", "markdown"}))
        ->capture_default_str();
    return [format] {
        write_stdout(rules_table(*format));
        return kExitClean;
    };
}

Runner add_explain_command(CLI::App& app) {
    auto code = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("explain", "Explain one rule in full");
    cmd->add_option("rule", *code, "A rule code (V401) or name (unknown-variable)")->required();
    return [code] {
        const Rule* r = find_rule(*code);
        if (r == nullptr) {
            std::fprintf(stderr, "armlint: unknown rule `%s`; `armlint rules` lists them\n",
                         code->c_str());
            return kExitUsage;
        }
        write_stdout(fmt::format(
            "{} {} ({})\n\n{}\n\n{}\n\nWhat Forge does:\n  {}\n\nHow to fix it:\n  {}\n\n"
            "Bad:\n  {}\n\nGood:\n  {}\n",
            r->code, r->name, severity_name(r->severity), r->summary, r->description, r->forge,
            r->fix, r->bad.empty() ? "(an empty file)" : r->bad, r->good));
        return kExitClean;
    };
}

}  // namespace armlint::cli
