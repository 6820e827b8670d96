// `armlint sample` on any armature that checks without errors, at times and poll windows taken
// from the input (sample_request.hpp): no crash, no hang, no UB, and every format's output is
// valid UTF-8 (the JSON format valid JSON). The work is bounded by the request's limits and by
// libFuzzer's -max_len.
#include <rapidjson/document.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "armlint/check.hpp"
#include "armlint/utf8.hpp"
#include "invariants.hpp"
#include "sample_request.hpp"

namespace {

void require_outputs(const armlint::SampleReport& report) {
    using namespace armlint;
    for (SampleFormat format : {SampleFormat::table, SampleFormat::csv, SampleFormat::json}) {
        const std::string text = render_sample(report, format);
        fuzz::require(is_valid_utf8(text), "a sample output is not UTF-8");
        if (format != SampleFormat::json) continue;
        rapidjson::Document document;
        document.Parse<rapidjson::kParseValidateEncodingFlag>(text.c_str(), text.size());
        fuzz::require(!document.HasParseError(), "sample --format json is not valid JSON");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace armlint;
    fuzz::SampleInput input =
        fuzz::split_sample_input(std::string_view(reinterpret_cast<const char*>(data), size));
    MemorySource source("fuzz/sample.json", std::string(input.file));
    CheckOptions options;
    options.build_armature = true;
    FileCheck file = check_file(source, FileKind::armature, options);
    if (file.sink.has_errors() || !file.armature) return 0;
    const Armature& armature = *file.armature;
    if (input.first_clip_only && !armature.clips.empty()) {
        input.request.clips.push_back(armature.clips.front().name);
    }
    if (input.request.times.empty()) input.request.times = {0.0f, 0.25f, 0.5f, 0.75f};
    require_outputs(sample_armature(armature, source.name(), input.request));
    return 0;
}
