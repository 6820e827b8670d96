#include <array>

#include "armlint/evaluate.hpp"

namespace armlint {

std::string_view eval_error_kind_name(EvalErrorKind kind) {
    static constexpr std::array<std::string_view, 14> kNames = {
        "sample_out_of_bounds", "duplicate_variable", "empty_weights",  "duplicate_element_index",
        "poll_hangs",           "poll_never_ends",    "unknown_clip",   "unresolved_parameter",
        "unresolved_clip",      "missing_argument",   "stack_overflow", "unknown_state",
        "no_transition",        "not_evaluated",
    };
    return kNames[static_cast<std::size_t>(kind)];
}

std::string EvalError::message() const {
    std::string context;
    auto add = [&context](std::string part) {
        if (!context.empty()) context += ", ";
        context += part;
    };
    if (!clip.empty()) add("clip '" + clip + "'");
    if (!joint.empty()) add("joint '" + joint + "'");
    if (variable) add("variable " + std::string(variable_name(*variable)));
    if (element_index) add("element " + std::to_string(*element_index));
    return context.empty() ? detail : context + ": " + detail;
}

}  // namespace armlint
