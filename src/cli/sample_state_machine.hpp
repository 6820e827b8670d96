// `armlint sample ASM --state NAME`: evaluates a state's clip tree (state_sample_report.hpp).
#pragma once

#include <string>
#include <vector>

#include "armlint/sample_report.hpp"
#include "armlint/source.hpp"

namespace armlint::cli {

struct StateSampleSettings {
    std::string path;                 // the ASM file as given (its pack root is found from it)
    std::string name;                 // the ASM file as messages print it
    std::string state;                // empty: the start state
    std::vector<std::string> params;  // "name=value"
    SampleRequest request;            // times, poll windows, joints, matrix, elements
    SampleFormat format = SampleFormat::table;
    std::string list;  // --list states: print the states instead of sampling
};

int run_sample_state_machine(Source& source, const StateSampleSettings& settings);

}  // namespace armlint::cli
