// `armlint sample ARMATURE`: the document streamed to standard output as it is evaluated, one
// time at a time, several clips at once (-j) but printed in clip order. Memory stays the same
// however many times are asked for, and a reader that goes away (`| head`) ends the run.
#pragma once

#include <set>
#include <string>

#include "armlint/sample_report.hpp"

namespace armlint::cli {

struct StreamResult {
    std::set<std::string> errors;  // the evaluation errors met (every message once)
    bool reader_gone = false;      // standard output was closed before the end
};

StreamResult stream_sample(const Armature& armature, const std::string& file,
                           const SampleRequest& request, SampleFormat format, unsigned jobs);

}  // namespace armlint::cli
