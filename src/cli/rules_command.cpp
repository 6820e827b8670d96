// `armlint rules` and `armlint explain CODE`: the rule table, for people.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include <rapidjson/prettywriter.h>
#include <rapidjson/stringbuffer.h>

#include "armlint/policy.hpp"
#include "armlint/rules.hpp"
#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "cli/commands.hpp"
#include "cli/explanation.hpp"

namespace armlint::cli {

namespace {
// Markdown pipes inside a table cell must be escaped.
std::string cell(std::string_view text) {
    std::string out;
    for (char c : text)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

// Every rule with its texts and its examples as whole documents (invalid UTF-8 as U+FFFD), for
// tools: tests/schema_validate.py runs the examples through the JSON Schema.
std::string rules_json() {
    rapidjson::StringBuffer buffer;
    rapidjson::PrettyWriter<rapidjson::StringBuffer> w(buffer);
    w.SetIndent(' ', 2);
    auto member = [&](std::string_view key, std::string_view value) {
        w.Key(key.data(), static_cast<rapidjson::SizeType>(key.size()));
        const std::string text = valid_utf8(value);
        w.String(text.data(), static_cast<rapidjson::SizeType>(text.size()));
    };
    w.StartArray();
    for (const Rule& r : all_rules()) {
        w.StartObject();
        member("code", r.code);
        member("name", r.name);
        member("severity", severity_name(r.severity));
        member("kind", r.kind == RuleKind::syntax  ? "syntax"
                       : r.kind == RuleKind::value ? "value"
                                                   : "pack");
        member("summary", r.summary);
        member("description", r.description);
        member("forge", r.forge);
        member("fix", r.fix);
        member("automatic_fix", fix_kind_name(r.fix_kind));
        member("bad", r.bad);
        member("good", r.good);
        member("bad_document", example_document(r, r.bad));
        member("good_document", example_document(r, r.good));
        w.EndObject();
    }
    w.EndArray();
    return std::string(buffer.GetString(), buffer.GetSize()) + "\n";
}

// The fix column: which fix `check --fix` has for the rule, or `-`.
std::string_view fix_column(const Rule& r) {
    return r.fix_kind == FixKind::none ? "-" : fix_kind_name(r.fix_kind);
}

std::string rules_table(const std::string& format, const std::vector<RuleId>& rules) {
    if (format == "json") return rules_json();
    std::string out;
    if (format == "markdown") {
        out += "| code | name | severity | fix | summary |\n|---|---|---|---|---|\n";
        for (RuleId id : rules) {
            const Rule& r = rule_info(id);
            out += fmt::format("| {} | `{}` | {} | {} | {} |\n", r.code, r.name,
                               severity_name(r.severity), fix_column(r), cell(r.summary));
        }
        return out;
    }
    for (RuleId id : rules) {
        const Rule& r = rule_info(id);
        out += fmt::format("{}  {:<26} {:<8} {:<6} {}\n", r.code, r.name, severity_name(r.severity),
                           fix_column(r), r.summary);
    }
    return out;
}

// Whether `check --fix` repairs it, and how sure the fix is.
std::string automatic_fix(const Rule& r) {
    switch (r.fix_kind) {
        case FixKind::none:
            return "None: armlint has no fix for it.";
        case FixKind::safe:
            return fmt::format("Safe (applied by --fix): {}", r.automatic_fix);
        case FixKind::unsafe:
            return fmt::format("Unsafe (applied by --fix --unsafe-fixes only): {}",
                               r.automatic_fix);
    }
    return {};
}

}  // namespace

// The full text of a rule, as `explain` prints it (and `armlint lsp` shows it on hover).
std::string explanation(const Rule& r) {
    return fmt::format(
        "{} {} ({})\n\n{}\n\n{}\n\nWhat Forge does:\n  {}\n\nHow to fix it:\n  {}\n\n"
        "Automatic fix:\n  {}\n\nBad:\n  {}\n\nGood:\n  {}\n",
        r.code, r.name, severity_name(r.severity), r.summary, r.description, r.forge, r.fix,
        automatic_fix(r), r.bad.empty() ? "(an empty file)" : printable(r.bad), printable(r.good));
}

namespace {

// A code or a name: its full text; a prefix (`V4`) or ALL: the family's list; else the
// nearest code or name.
int explain(const std::string& written) {
    if (const Rule* r = find_rule(written)) {
        write_stdout(explanation(*r));
        return kExitClean;
    }
    if (const std::vector<RuleId> family = rules_matching(written); !family.empty()) {
        write_stdout(rules_table("text", family) +
                     "\n'armlint explain CODE' prints the full text of one of them.\n");
        return kExitClean;
    }
    std::vector<std::string_view> known;
    for (const Rule& r : all_rules()) {
        known.push_back(r.code);
        known.push_back(r.name);
    }
    std::string message = "armlint: unknown rule `" + written + "`";
    if (auto best = closest_name(written, known)) {
        message += "; did you mean `" + std::string(*best) + "`?";
    } else {
        message += "; `armlint rules` lists them";
    }
    std::fprintf(stderr, "%s\n", message.c_str());
    return kExitUsage;
}

std::vector<RuleId> every_rule() {
    std::vector<RuleId> ids;
    for (const Rule& r : all_rules())
        ids.push_back(r.id);
    return ids;
}

}  // namespace

Runner add_rules_command(Parser& parser) {
    auto format = std::make_shared<std::string>("text");
    Command cmd =
        parser.add_command("rules", "List every rule: code, name, default severity and summary");
    cmd.option("--format", *format,
               "text (default); markdown: the table of the README's rule list; json: every "
               "rule with its texts and examples, for tools")
        .text("text|markdown|json")
        .one_of({"text", "markdown", "json"});
    return [format](const CommandLine&) {
        write_stdout(rules_table(*format, every_rule()));
        return kExitClean;
    };
}

Runner add_explain_command(Parser& parser) {
    auto code = std::make_shared<std::string>();
    Command cmd = parser.add_command("explain", "Explain one rule in full, or list a family");
    cmd.option("RULE", *code,
               "A rule code (V401), a name (unknown-variable), or a code prefix (V4) for "
               "the list of that family")
        .text("REQUIRED")
        .required();
    return [code](const CommandLine&) { return explain(*code); };
}

}  // namespace armlint::cli
