// `armlint explain` takes a code, a name or a prefix and suggests the nearest when unknown; the
// text format points at it once per code.
#include <gtest/gtest.h>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(Explain, APrefixListsTheFamily) {
    const auto run = run_armlint({"explain", "V4"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_NE(run.out.find("V401  unknown-variable"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("V410  axis-without-angle"), std::string::npos);
    EXPECT_EQ(run.out.find("C301"), std::string::npos);
    EXPECT_EQ(run_armlint({"explain", "v4"}).out, run.out);  // codes are case-insensitive
}

TEST(Explain, UnknownSuggestsTheNearestCodeOrName) {
    const auto name = run_armlint({"explain", "unknown-variabel"});
    EXPECT_EQ(name.exit_code, 2);
    EXPECT_EQ(name.err,
              "armlint: unknown rule `unknown-variabel`; did you mean `unknown-variable`?\n");
    const auto code = run_armlint({"explain", "V4011"});
    EXPECT_EQ(code.exit_code, 2);
    EXPECT_NE(code.err.find("did you mean `V401`?"), std::string::npos) << code.err;
    const auto nothing = run_armlint({"explain", "zzzzzzzz"});
    EXPECT_EQ(nothing.exit_code, 2);
    EXPECT_NE(nothing.err.find("`armlint rules` lists them"), std::string::npos);
}

TEST(Explain, TextPointsAtItOncePerCode) {
    // Two unknown variables (V401) and one unknown key (K102).
    const char* twice = R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": true,
      "joint_clips": {"lid": [{"variable": "offset_q", "type": "uniform",
      "interpolation": "linear", "samples": [0, 0.5]}, {"variable": "offset_r",
      "type": "uniform", "interpolation": "linear", "samples": [0]}]}, "events": {}, "x": 1}}})";
    const auto run = run_armlint({"check", "-"}, twice);
    EXPECT_EQ(count(run.out, "error[V401]"), 2u) << run.out;
    EXPECT_EQ(count(run.out, "= see: armlint explain V401\n"), 1u) << run.out;
    EXPECT_EQ(count(run.out, "= see: armlint explain K102\n"), 1u);
    // The line belongs to the first V401 diagnostic, before the second one starts.
    EXPECT_LT(run.out.find("= see: armlint explain V401"), run.out.rfind("error[V401]"));
}

}  // namespace
}  // namespace armlint
