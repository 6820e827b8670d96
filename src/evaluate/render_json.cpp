// `armlint sample --format json`: one compact line, in this shape (extra keys: "error"):
//   {"file":…,"clips":[{"name":…,"loop":…,"samples":[{"t":…,"joints":[{"joint":…,
//    "variables":{"offset_x":…},"matrix":[16 numbers]}],"elements":[{"index":0,
//    "matrix":[16 numbers] or null}]}],"events":[{"from":…,"to":…,"fired":[{"text":…,
//    "offset":…}]}]}]}
// "matrix" only with with_matrix, "elements" only with with_elements, "events" only when
// poll windows were requested. Floats are shortest round-trip; NaN/±Infinity are strings.
// Whatever failed carries "error":{"kind":…,"message":…}: a failed joint has empty
// "variables" (and "matrix":null), a failed element "matrix":null, a failed poll no "fired"
// events, and a failed clip (init error, unknown name) empty "samples" and "events".
#include <cstdio>

#include "armlint/float_format.hpp"
#include "armlint/sample_report.hpp"

namespace armlint {

namespace {

std::string json_string(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char escaped[8];
                    std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
                    out += escaped;
                } else {
                    out += c;  // UTF-8 passes through unchanged
                }
        }
    }
    return out + "\"";
}

std::string json_matrix(const Matrix4& m) {
    std::string out = "[";
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (i > 0) out += ",";
        out += format_float_json(m[i]);
    }
    return out + "]";
}

std::string json_error(const EvalError& error) {
    return ",\"error\":{\"kind\":" + json_string(eval_error_kind_name(error.kind)) +
           ",\"message\":" + json_string(error.message()) + "}";
}

std::string json_joint(const JointSample& joint, bool with_matrix) {
    std::string out = "{\"joint\":" + json_string(joint.joint) + ",\"variables\":{";
    for (std::size_t i = 0; i < joint.variables.size(); ++i) {
        if (i > 0) out += ",";
        out += json_string(variable_name(joint.variables[i].variable)) + ":" +
               format_float_json(joint.variables[i].value);
    }
    out += "}";
    if (with_matrix) out += ",\"matrix\":" + (joint.matrix ? json_matrix(*joint.matrix) : "null");
    if (joint.error) out += json_error(*joint.error);
    return out + "}";
}

std::string json_element(const ElementSample& element) {
    std::string out = "{\"index\":" + std::to_string(element.index) +
                      ",\"matrix\":" + (element.matrix ? json_matrix(*element.matrix) : "null");
    if (element.error) out += json_error(*element.error);
    return out + "}";
}

std::string json_sample(const TimeSample& sample, const SampleReport& report) {
    std::string out = "{\"t\":" + format_float_json(sample.t) + ",\"joints\":[";
    for (std::size_t i = 0; i < sample.joints.size(); ++i) {
        if (i > 0) out += ",";
        out += json_joint(sample.joints[i], report.with_matrix);
    }
    out += "]";
    if (report.with_elements) {
        out += ",\"elements\":[";
        for (std::size_t i = 0; i < sample.elements.size(); ++i) {
            if (i > 0) out += ",";
            out += json_element(sample.elements[i]);
        }
        out += "]";
    }
    return out + "}";
}

std::string json_poll(const PollSample& poll) {
    std::string out = "{\"from\":" + format_float_json(poll.window.from) +
                      ",\"to\":" + format_float_json(poll.window.to) + ",\"fired\":[";
    for (std::size_t i = 0; i < poll.fired.size(); ++i) {
        if (i > 0) out += ",";
        out += "{\"text\":" + json_string(poll.fired[i].text) +
               ",\"offset\":" + format_float_json(poll.fired[i].offset) + "}";
    }
    out += "]";
    if (poll.error) out += json_error(*poll.error);
    return out + "}";
}

std::string json_clip(const ClipSample& clip, const SampleReport& report) {
    std::string out = "{\"name\":" + json_string(clip.name) +
                      ",\"loop\":" + (clip.loop ? "true" : "false") + ",\"samples\":[";
    for (std::size_t i = 0; i < clip.samples.size(); ++i) {
        if (i > 0) out += ",";
        out += json_sample(clip.samples[i], report);
    }
    out += "]";
    if (report.with_events) {
        out += ",\"events\":[";
        for (std::size_t i = 0; i < clip.polls.size(); ++i) {
            if (i > 0) out += ",";
            out += json_poll(clip.polls[i]);
        }
        out += "]";
    }
    if (clip.error) out += json_error(*clip.error);
    return out + "}";
}

}  // namespace

std::string render_sample_json(const SampleReport& report) {
    std::string out = "{\"file\":" + json_string(report.file) + ",\"clips\":[";
    for (std::size_t i = 0; i < report.clips.size(); ++i) {
        if (i > 0) out += ",";
        out += json_clip(report.clips[i], report);
    }
    return out + "]}\n";
}

}  // namespace armlint
