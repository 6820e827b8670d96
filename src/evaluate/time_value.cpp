// TimeValues' ITimeValue.apply in float32 (asm-behaviour.md §2 "Time values", §3 run-time rows).
//
// Java semantics assumed for an operator string (SimpleExprValue): r starts as the input; for
// the i-th character the argument a = args.get(i).apply(input) is evaluated first (so a missing
// argument throws IndexOutOfBoundsException only after the earlier ones were evaluated, and
// arguments past the last character are never evaluated), then, all in float unless noted:
//   + - * /   r op= a                                  (float; a / 0 gives Inf or NaN)
//   m M       Math.min / Math.max (NaN wins, -0 < +0)
//   r R       (float) Math.floor(r / a) * a, (float) Math.ceil(r / a) * a: the quotient is a
//             float, floored in double, narrowed, then multiplied in float
//   f         r -= Math.floor(r / a) * a: a compound assignment whose right side is double, so
//             r is widened, the subtraction is done in double and narrowed once
//   F         (float) Math.ceil(r / a) * a - r, in float
#include <cmath>
#include <string>
#include <vector>

#include "armlint/evaluate_state_machine.hpp"
#include "java_float.hpp"

namespace armlint {

namespace {

EvalError time_value_error(EvalErrorKind kind, std::string detail) {
    EvalError error;
    error.kind = kind;
    error.detail = std::move(detail);
    return error;
}

float apply_operator(char op, float r, float a) {
    switch (op) {
        case '+':
            return r + a;
        case '-':
            return r - a;
        case '*':
            return r * a;
        case '/':
            return r / a;
        case 'm':
            return java::min_float(r, a);
        case 'M':
            return java::max_float(r, a);
        case 'r':
            return static_cast<float>(std::floor(static_cast<double>(r / a))) * a;
        case 'R':
            return static_cast<float>(std::ceil(static_cast<double>(r / a))) * a;
        case 'f':
            return static_cast<float>(static_cast<double>(r) -
                                      std::floor(static_cast<double>(r / a)) *
                                          static_cast<double>(a));
        case 'F':
            return static_cast<float>(std::ceil(static_cast<double>(r / a))) * a - r;
        default:
            return r;  // the grammar admits only [+\-*/mMrRfF]; Forge's switch ignores others
    }
}

// One evaluation, with the parameters being resolved on the way (a name met again is Forge's
// endless ParameterValue recursion).
class TimeValueEvaluator {
  public:
    TimeValueEvaluator(const StateMachine& machine, const CustomParameters& custom)
        : machine_(machine), custom_(custom) {}

    EvalResult<float> evaluate(const TimeValue& value, float input) {
        if (depth_ >= kMaxEvaluationDepth) {
            return time_value_error(EvalErrorKind::stack_overflow,
                                    "time values nested deeper than armlint follows (" +
                                        std::to_string(kMaxEvaluationDepth) +
                                        "): Forge's stack may overflow (StackOverflowError)");
        }
        ++depth_;
        EvalResult<float> result = evaluate_form(value, input);
        --depth_;
        return result;
    }

  private:
    EvalResult<float> evaluate_form(const TimeValue& value, float input) {
        switch (value.form) {
            case TimeValue::Form::constant:
                return value.constant;
            case TimeValue::Form::identity:
                return input;
            case TimeValue::Form::parameter:
                return parameter(value.name, input);
            case TimeValue::Form::compose:
                return compose(value, input);
            case TimeValue::Form::arithmetic:
                return arithmetic(value, input);
        }
        return input;
    }

    EvalResult<float> parameter(const std::string& name, float input) {
        if (const TimeValue* own = machine_.parameter(name)) {
            for (const std::string& open : resolving_) {
                if (open == name) return cycle(name);
            }
            resolving_.push_back(name);
            EvalResult<float> result = evaluate(*own, input);
            resolving_.pop_back();
            return result;
        }
        if (auto custom = custom_.find(name); custom != custom_.end()) return custom->second;
        return time_value_error(EvalErrorKind::unresolved_parameter,
                                "Couldn't resolve parameter value " + name +
                                    ": Forge throws IllegalArgumentException (define it in "
                                    "`parameters` or pass it with --param " +
                                    name + "=VALUE)");
    }

    EvalError cycle(const std::string& name) const {
        std::string path;
        for (const std::string& open : resolving_)
            path += "#" + open + " -> ";
        return time_value_error(EvalErrorKind::stack_overflow,
                                "parameter reference cycle " + path + "#" + name +
                                    ": Forge recurses until StackOverflowError");
    }

    // CompositionValue: g.apply(f.apply(input)).
    EvalResult<float> compose(const TimeValue& value, float input) {
        if (value.arguments.size() != 2) {
            return time_value_error(EvalErrorKind::missing_argument,
                                    "compose needs exactly 2 arguments (Forge fails the load)");
        }
        EvalResult<float> inner = evaluate(value.arguments[1], input);
        if (!inner) return inner;
        return evaluate(value.arguments[0], *inner);
    }

    EvalResult<float> arithmetic(const TimeValue& value, float input) {
        float result = input;
        for (std::size_t i = 0; i < value.operators.size(); ++i) {
            if (i >= value.arguments.size()) {
                return time_value_error(
                    EvalErrorKind::missing_argument,
                    "operator string \"" + value.operators + "\" has " +
                        std::to_string(value.operators.size()) + " characters but " +
                        std::to_string(value.arguments.size()) +
                        (value.arguments.size() == 1 ? " argument" : " arguments") +
                        ": Forge throws IndexOutOfBoundsException (index " + std::to_string(i) +
                        ") on every evaluation");
            }
            EvalResult<float> argument = evaluate(value.arguments[i], input);
            if (!argument) return argument;
            result = apply_operator(value.operators[i], result, *argument);
        }
        return result;
    }

    const StateMachine& machine_;
    const CustomParameters& custom_;
    std::vector<std::string> resolving_;
    std::size_t depth_ = 0;
};

}  // namespace

EvalResult<float> evaluate_time_value(const TimeValue& value, float input,
                                      const StateMachine& machine, const CustomParameters& custom) {
    return TimeValueEvaluator(machine, custom).evaluate(value, input);
}

}  // namespace armlint
