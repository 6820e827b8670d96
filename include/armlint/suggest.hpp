// "Did you mean ...?": the closest of a set of known names to what the user wrote.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace armlint {

// Optimal-string-alignment distance (insertions, deletions, substitutions, transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `written`: an exact case-insensitive match first, then a candidate
// that `written` is a prefix of (at least 3 characters), then the smallest edit distance within
// a limit that grows with the length (so `xyz` suggests nothing).
std::optional<std::string_view> closest_name(std::string_view written,
                                             std::span<const std::string_view> candidates);

// closest_name, when no other candidate is as close: the one name a fix may put in its place.
std::optional<std::string_view> sole_closest_name(std::string_view written,
                                                  std::span<const std::string_view> candidates);

// The help line for a name nobody knows: "did you mean `x`?" when a candidate is close, else
// `fallback` followed by every candidate ("`a`, `b`, `c`").
std::string did_you_mean(std::string_view written, std::span<const std::string_view> candidates,
                         std::string_view fallback);

}  // namespace armlint
