#include "armlint/suggest.hpp"

#include <gtest/gtest.h>

#include "armlint/armature.hpp"

namespace armlint {
namespace {

TEST(Suggest, EditDistance) {
    EXPECT_EQ(edit_distance("angle", "angle"), 0u);
    EXPECT_EQ(edit_distance("angel", "angle"), 1u);  // a transposition counts once
    EXPECT_EQ(edit_distance("ofset_x", "offset_x"), 1u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(Suggest, ClosestVariable) {
    EXPECT_EQ(closest_name("Offset_X", kVariableNames), "offset_x");
    EXPECT_EQ(closest_name("ofset_x", kVariableNames), "offset_x");
    EXPECT_EQ(closest_name("angel", kVariableNames), "angle");
    EXPECT_EQ(closest_name("rotation_x", kVariableNames), std::nullopt);
    EXPECT_EQ(closest_name("xyz", kVariableNames), std::nullopt);
}

TEST(Suggest, PrefixOfAName) {
    constexpr std::string_view keys[] = {"variable", "type", "interpolation", "samples"};
    EXPECT_EQ(closest_name("interp", keys), "interpolation");
    EXPECT_EQ(closest_name("sample", keys), "samples");
    EXPECT_EQ(closest_name("in", keys), std::nullopt);
}

}  // namespace
}  // namespace armlint
