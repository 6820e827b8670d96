// The compass letters of a preview SVG (`<text class="compass..." data-direction="N" x y>`), for
// the tests that check every view names its four directions where they can be read.
#pragma once

#include <regex>
#include <string>
#include <vector>

namespace armlint::testing {

struct CompassLabel {
    std::string direction;
    double x = 0, y = 0;
};

inline std::vector<CompassLabel> compass_labels(const std::string& svg) {
    std::vector<CompassLabel> out;
    const std::regex label(
        R"re(<text class="compass[^"]*" data-direction="([^"]+)" x="(-?[0-9.]+)" y="(-?[0-9.]+)")re");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label);
         it != std::sregex_iterator(); ++it) {
        out.push_back({(*it)[1], std::stod((*it)[2]), std::stod((*it)[3])});
    }
    return out;
}

}  // namespace armlint::testing
