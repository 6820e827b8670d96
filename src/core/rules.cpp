// THE rule table, kRules below: one entry per rule, in RuleId order (checked at compile time).
// Its rows are written one family to a file beside the code that emits them
// (src/<module>/rules_<family>.inc, designated initialisers), included into this one array. Facts
// about what Forge does come from ../shared/forge-behaviour.md, measured on Forge 1.12.2 and
// Gson 2.8.0.
#include "armlint/rules.hpp"

#include <algorithm>
#include <cctype>

namespace armlint {

namespace {

using enum RuleId;
constexpr Severity E = Severity::error;
constexpr Severity W = Severity::warning;
constexpr Severity I = Severity::info;
constexpr RuleKind SYN = RuleKind::syntax;
constexpr RuleKind VAL = RuleKind::value;
constexpr RuleKind PACK = RuleKind::pack;

constexpr Rule kRules[] = {
// The families in RuleId's order, not the alphabet's (so clang-format must not sort them).
// clang-format off
#include "json/rules_syntax.inc"                      // S: syntax and encoding
#include "json/rules_keys.inc"                        // K: keys and kinds
#include "kinds/armature/rules_joints.inc"            // J: joints
#include "kinds/armature/rules_clips.inc"             // C: clips
#include "kinds/armature/rules_variable_clips.inc"    // V: variable clips
#include "kinds/armature/rules_events.inc"            // E: events
#include "pack/rules_models.inc"                      // M: models, across the pack
#include "kinds/state_machine/rules.inc"              // A: animation state machines
    // clang-format on
};

static_assert(std::size(kRules) == kRuleCount, "every RuleId needs exactly one table entry");

// Row i is RuleId i, so rule_info() is an index.
constexpr bool in_rule_id_order() {
    for (std::size_t i = 0; i < std::size(kRules); ++i) {
        if (static_cast<std::size_t>(kRules[i].id) != i) return false;
    }
    return true;
}
static_assert(in_rule_id_order(), "the rows must be in RuleId order");

// A code is a capital letter and three digits; within a family (one letter) the codes rise, and
// no code or name is used twice (codes and names are what users' configurations say).
constexpr bool well_formed(std::string_view code) {
    return code.size() == 4 && code[0] >= 'A' && code[0] <= 'Z' && code[1] >= '0' &&
           code[1] <= '9' && code[2] >= '0' && code[2] <= '9' && code[3] >= '0' && code[3] <= '9';
}
constexpr bool codes_and_names_are_unique() {
    for (std::size_t i = 0; i < std::size(kRules); ++i) {
        if (!well_formed(kRules[i].code) || kRules[i].name.empty()) return false;
        for (std::size_t j = 0; j < i; ++j) {
            if (kRules[j].code == kRules[i].code || kRules[j].name == kRules[i].name) return false;
            if (kRules[j].code[0] == kRules[i].code[0] && kRules[j].code > kRules[i].code) {
                return false;
            }
        }
    }
    return true;
}
static_assert(codes_and_names_are_unique(), "rule codes must be unique and rise in each family");

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

}  // namespace

ExampleDocument example_placed(const Rule& rule, std::string_view fragment) {
    const std::string_view base = kExampleArmature;
    const std::string_view target = rule.example_target;
    const std::string whole(fragment);
    if (target.empty()) return {whole, 0, whole.size()};
    constexpr std::string_view kGap = "...";
    const std::size_t target_gap = target.find(kGap);
    if (target_gap == std::string_view::npos) {
        std::string out(base);
        const std::size_t at = out.find(target);
        if (at == std::string::npos) return {out, 0, 0};
        out.replace(at, target.size(), fragment);
        return {out, at, at + fragment.size()};
    }
    // "A...B": from the first A to the first B after it; a fragment "C...D" keeps what was in
    // between, a fragment without "..." replaces all of it.
    const std::string_view before = target.substr(0, target_gap);
    const std::string_view after = target.substr(target_gap + kGap.size());
    const std::size_t from = base.find(before);
    if (from == std::string_view::npos) return {std::string(base), 0, 0};
    const std::size_t middle = from + before.size();
    const std::size_t to = base.find(after, middle);
    if (to == std::string_view::npos) return {std::string(base), 0, 0};
    std::string replacement(fragment);
    if (const std::size_t gap = fragment.find(kGap); gap != std::string_view::npos) {
        replacement = std::string(fragment.substr(0, gap)) +
                      std::string(base.substr(middle, to - middle)) +
                      std::string(fragment.substr(gap + kGap.size()));
    }
    return {std::string(base.substr(0, from)) + replacement +
                std::string(base.substr(to + after.size())),
            from, from + replacement.size()};
}

std::string example_document(const Rule& rule, std::string_view fragment) {
    return example_placed(rule, fragment).text;
}

std::string_view fix_kind_name(FixKind kind) {
    switch (kind) {
        case FixKind::none:
            return "none";
        case FixKind::safe:
            return "safe";
        case FixKind::unsafe:
            return "unsafe";
    }
    return "none";
}

std::span<const Rule> all_rules() {
    return kRules;
}

const Rule& rule_info(RuleId id) {
    return kRules[static_cast<std::size_t>(id)];
}

const Rule* find_rule(std::string_view code_or_name) {
    for (const Rule& r : kRules) {
        if (iequals(r.code, code_or_name) || r.name == code_or_name) return &r;
    }
    return nullptr;
}

std::string_view severity_name(Severity s) {
    switch (s) {
        case Severity::error:
            return "error";
        case Severity::warning:
            return "warning";
        case Severity::info:
            return "info";
    }
    return "error";
}

std::optional<Severity> severity_from_name(std::string_view name) {
    if (name == "error") return Severity::error;
    if (name == "warning") return Severity::warning;
    if (name == "info") return Severity::info;
    return std::nullopt;
}

}  // namespace armlint
