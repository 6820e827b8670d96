// The start-up rows of the benchmark: whole processes that do (almost) nothing but start, timed
// side by side in one loop so that a busy machine slows them alike and their ratios hold.
#pragma once

#include <string>

namespace armlint::bench {

struct StartupTimes {
    double one_file = 1e300;  // armlint check -q FILE
    double version = 1e300;   // armlint --version
    double hello = 1e300;     // the hello-world reference (hello.cpp)
    double true_ = 1e300;     // /bin/true
    long one_file_rss_kb = 0;
    long version_rss_kb = 0;
    long hello_rss_kb = 0;
    long true_rss_kb = 0;
};

// The best of `runs` rounds, each running the four processes once, one after the other, in
// `dir`. False (and a message) when one of them did not exit 0.
bool measure_startup(const std::string& armlint, const std::string& hello,
                     const std::string& small_file, const std::string& dir, int runs,
                     StartupTimes& times);

}  // namespace armlint::bench
