#include "armlint/diagnostic.hpp"

namespace armlint {

Diagnostic rule_diagnostic(RuleId rule, Span span, std::string message, std::string pointer) {
    const Rule& r = rule_info(rule);
    Diagnostic d;
    d.rule = rule;
    d.severity = r.severity;
    d.span = span;
    d.pointer = std::move(pointer);
    d.message = std::move(message);
    d.help = std::string(r.fix);
    d.note = std::string(r.forge);
    return d;
}

}  // namespace armlint
