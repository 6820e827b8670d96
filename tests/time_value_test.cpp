// Time values (TimeValues.java, asm-behaviour.md §2 "Time values"): every form and every
// operator character against float32 values derived by hand, the corpus's operator strings,
// reference cycles, missing parameters and arity errors (§3).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "armlint/evaluate_state_machine.hpp"
#include "support/state_machines.hpp"

namespace armlint {
namespace {

using namespace armlint::testing;

constexpr float kInf = std::numeric_limits<float>::infinity();

float eval(const TimeValue& value, float input, const StateMachine& machine = {},
           const CustomParameters& custom = {}) {
    EvalResult<float> result = evaluate_time_value(value, input, machine, custom);
    EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message());
    return result ? *result : std::nanf("");
}

EvalError eval_error(const TimeValue& value, const StateMachine& machine = {},
                     const CustomParameters& custom = {}) {
    EvalResult<float> result = evaluate_time_value(value, 1.0f, machine, custom);
    EXPECT_FALSE(result.has_value());
    return result ? EvalError{} : result.error();
}

std::uint32_t bits(float v) {
    return std::bit_cast<std::uint32_t>(v);
}

// One operator on r = input and a constant argument.
float op(char c, float r, float a) {
    return eval(operators(std::string(1, c), {number(a)}), r);
}

TEST(TimeValue, ConstantIdentityAndCompose) {
    EXPECT_EQ(eval(number(2.5f), 7.0f), 2.5f);
    EXPECT_EQ(eval(identity_value(), 0.3f), 0.3f);
    // g(f(x)): (1 + 1) * 2, not 1 * 2 + 1.
    EXPECT_EQ(eval(compose(operators("*", {number(2)}), operators("+", {number(1)})), 1.0f), 4.0f);
}

TEST(TimeValue, ParametersTheFileFirstThenTheCustomOnes) {
    StateMachine machine;
    machine.parameters = {{"cycle_length", number(2)}, {"x", number(1)}};
    EXPECT_EQ(eval(parameter("cycle_length"), 0.0f, machine), 2.0f);
    EXPECT_EQ(eval(parameter("click_time"), 0.0f, machine, {{"click_time", 2.5f}}), 2.5f);
    EXPECT_EQ(eval(parameter("x"), 0.0f, machine, {{"x", 2.0f}}), 1.0f);  // the ASM wins
    // A parameter is a time value of the same input: p = input * q.
    machine.parameters.push_back({"p", operators("*", {parameter("cycle_length")})});
    EXPECT_EQ(eval(parameter("p"), 0.75f, machine), 1.5f);
    // The same parameter twice in one expression is no cycle: (1 + 2) * 2.
    EXPECT_EQ(eval(operators("+*", {parameter("cycle_length"), parameter("cycle_length")}), 1.0f,
                   machine),
              6.0f);
}

TEST(TimeValue, UnknownParameterIsForgesIllegalArgumentException) {
    const EvalError error = eval_error(parameter("nope"));
    EXPECT_EQ(error.kind, EvalErrorKind::unresolved_parameter);
    EXPECT_NE(error.message().find("Couldn't resolve parameter value nope"), std::string::npos);
}

TEST(TimeValue, ParameterCyclesAreStackOverflows) {
    StateMachine machine;
    machine.parameters = {{"p", parameter("q")}, {"q", parameter("p")}};
    EvalError error = eval_error(parameter("p"), machine);
    EXPECT_EQ(error.kind, EvalErrorKind::stack_overflow);
    EXPECT_NE(error.message().find("#p -> #q -> #p"), std::string::npos) << error.message();
    machine.parameters = {{"self", operators("+", {parameter("self")})}};
    EXPECT_EQ(eval_error(parameter("self"), machine).kind, EvalErrorKind::stack_overflow);
    // An argument past the last operator character is never evaluated: no cycle.
    machine.parameters = {{"p", operators("+", {number(1), parameter("p")})}};
    EXPECT_EQ(eval(parameter("p"), 0.5f, machine), 1.5f);
}

TEST(TimeValue, ArithmeticOperators) {
    EXPECT_EQ(op('+', 0.25f, 0.5f), 0.75f);
    EXPECT_EQ(op('-', 0.25f, 0.5f), -0.25f);
    EXPECT_EQ(op('*', 0.75f, 2.0f), 1.5f);
    EXPECT_EQ(op('/', 3.0f, 2.0f), 1.5f);
    // 0.1f + 1 = 1.1000000015 exactly, which rounds to 1.1f (0x3F8CCCCD) in float.
    EXPECT_EQ(bits(op('+', 0.1f, 1.0f)), 0x3F8CCCCDu);
}

TEST(TimeValue, MinAndMaxAreJavasMathMinAndMax) {
    EXPECT_EQ(op('m', 0.75f, 0.5f), 0.5f);
    EXPECT_EQ(op('M', 0.75f, 0.5f), 0.75f);
    EXPECT_TRUE(std::isnan(op('m', std::nanf(""), 1.0f)));
    EXPECT_TRUE(std::isnan(op('m', 1.0f, std::nanf(""))));
    EXPECT_TRUE(std::isnan(op('M', 1.0f, std::nanf(""))));
    EXPECT_EQ(bits(op('m', 0.0f, -0.0f)), 0x80000000u);  // min(+0, -0) is -0
    EXPECT_EQ(bits(op('m', -0.0f, 0.0f)), 0x80000000u);
    EXPECT_EQ(bits(op('M', -0.0f, 0.0f)), 0x00000000u);  // max(-0, +0) is +0
    EXPECT_EQ(bits(op('M', 0.0f, -0.0f)), 0x00000000u);
}

TEST(TimeValue, RoundingOperatorsOnExactValues) {
    // r = 0.75, a = 0.5: r / a = 1.5.
    EXPECT_EQ(op('r', 0.75f, 0.5f), 0.5f);   // floor(1.5) * 0.5
    EXPECT_EQ(op('R', 0.75f, 0.5f), 1.0f);   // ceil(1.5) * 0.5
    EXPECT_EQ(op('f', 0.75f, 0.5f), 0.25f);  // 0.75 - floor(1.5) * 0.5
    EXPECT_EQ(op('F', 0.75f, 0.5f), 0.25f);  // ceil(1.5) * 0.5 - 0.75
    EXPECT_EQ(op('r', -0.75f, 0.5f), -1.0f);
    EXPECT_EQ(op('f', -0.75f, 0.5f), 0.25f);  // a floor remainder, not fmod
}

TEST(TimeValue, LowerFIsComputedInDoubleAndNarrowedOnce) {
    // 0.7f = 93952408 * 2^-27 and 0.1f = 13421773 * 2^-27. The float quotient 6.99999977...
    // rounds to 7, so floor is 7.
    // r, R: 7 * 0.1f = 93952411 * 2^-27 rounds (float step 8 * 2^-27) to 93952408 * 2^-27 = 0.7f.
    EXPECT_EQ(op('r', 0.7f, 0.1f), 0.7f);
    EXPECT_EQ(op('R', 0.7f, 0.1f), 0.7f);
    // F: the same float product minus 0.7f is 0.
    EXPECT_EQ(op('F', 0.7f, 0.1f), 0.0f);
    // f: `r -= Math.floor(r / a) * a` multiplies and subtracts in double: 93952408 - 93952411
    // = -3 units of 2^-27, which a float holds exactly (a float-only product would give 0).
    EXPECT_EQ(op('f', 0.7f, 0.1f), -0x1.8p-26f);
}

TEST(TimeValue, DivisionByZeroGivesInfinityOrNaN) {
    EXPECT_EQ(op('/', 1.0f, 0.0f), kInf);
    EXPECT_EQ(op('/', -1.0f, 0.0f), -kInf);
    EXPECT_TRUE(std::isnan(op('/', 0.0f, 0.0f)));
    EXPECT_TRUE(std::isnan(op('r', 1.0f, 0.0f)));  // floor(Inf) * 0
    EXPECT_TRUE(std::isnan(op('f', 1.0f, 0.0f)));
}

TEST(TimeValue, TheCorpusOperatorStrings) {
    StateMachine machine;
    machine.parameters = {{"cycle_length", number(2)}, {"offset", number(1)}};
    const TimeValue cycle = parameter("cycle_length");
    const TimeValue offset = parameter("offset");
    EXPECT_EQ(eval(operators("/", {cycle}), 3.0f, machine), 1.5f);
    EXPECT_EQ(eval(operators("-", {offset}), 0.25f, machine), -0.75f);
    EXPECT_EQ(eval(operators("+", {offset}), 0.25f, machine), 1.25f);
    EXPECT_EQ(eval(operators("R", {number(1)}), 2.5f, machine), 3.0f);
    EXPECT_EQ(eval(operators("-/", {offset, cycle}), 4.0f, machine), 1.5f);  // (4 - 1) / 2
    EXPECT_EQ(eval(operators("*", {number(2)}), 0.75f, machine), 1.5f);
    // ceil((3 - 0.5) / 2) * 2 + 0.5 = ceil(1.25) * 2 + 0.5
    EXPECT_EQ(eval(operators("-R+", {number(0.5f), cycle, number(0.5f)}), 3.0f, machine), 4.5f);
    EXPECT_EQ(eval(operators("-*/", {offset, number(3), number(4)}), 3.0f, machine), 1.5f);
    // (t - 1) / 2, then at least 0 and at most 1.
    const TimeValue clamped = operators("-/Mm", {offset, cycle, number(0), number(1)});
    EXPECT_EQ(eval(clamped, 4.0f, machine), 1.0f);
    EXPECT_EQ(eval(clamped, 2.0f, machine), 0.5f);
    EXPECT_EQ(eval(clamped, 0.0f, machine), 0.0f);
}

TEST(TimeValue, FewerArgumentsThanOperatorsIsIndexOutOfBounds) {
    const EvalError error = eval_error(operators("+-", {number(1)}));
    EXPECT_EQ(error.kind, EvalErrorKind::missing_argument);
    EXPECT_NE(error.message().find("IndexOutOfBoundsException (index 1)"), std::string::npos)
        << error.message();
    // The arguments before the missing one are evaluated first.
    EXPECT_EQ(eval_error(operators("+-", {parameter("nope")})).kind,
              EvalErrorKind::unresolved_parameter);
    // Extra arguments are ignored.
    EXPECT_EQ(eval(operators("+", {number(1), number(5)}), 0.5f), 1.5f);
}

}  // namespace
}  // namespace armlint
