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
#include "render/sample/buffered_output.hpp"
#include "render/sample/json_pieces.hpp"
#include "report/escape.hpp"

namespace armlint::render {

namespace {

void json_float(std::string& out, float value) {
    append_float_json(out, value);
}

void json_joint(std::string& out, const JointSample& joint, bool with_matrix) {
    out += "{\"joint\":";
    json_string(out, joint.joint);
    out += ",\"variables\":{";
    for (std::size_t i = 0; i < joint.variables.size(); ++i) {
        if (i > 0) out += ',';
        out += '"';
        out += variable_name(joint.variables[i].variable);
        out += "\":";
        json_float(out, joint.variables[i].value);
    }
    out += '}';
    if (with_matrix) {
        out += ",\"matrix\":";
        if (joint.matrix) {
            json_matrix(out, *joint.matrix);
        } else {
            out += "null";
        }
    }
    if (joint.error) json_error(out, *joint.error);
    out += '}';
}

void json_element(std::string& out, const ElementSample& element) {
    out += "{\"index\":";
    out += std::to_string(element.index);
    out += ",\"matrix\":";
    if (element.matrix) {
        json_matrix(out, *element.matrix);
    } else {
        out += "null";
    }
    if (element.error) json_error(out, *element.error);
    out += '}';
}

void json_sample(std::string& out, const TimeSample& sample, const SampleReport& report) {
    out += "{\"t\":";
    json_float(out, sample.t);
    out += ",\"joints\":[";
    for (std::size_t i = 0; i < sample.joints.size(); ++i) {
        if (i > 0) out += ',';
        json_joint(out, sample.joints[i], report.with_matrix);
    }
    out += ']';
    if (report.with_elements) {
        out += ",\"elements\":[";
        for (std::size_t i = 0; i < sample.elements.size(); ++i) {
            if (i > 0) out += ',';
            json_element(out, sample.elements[i]);
        }
        out += ']';
    }
    out += '}';
}

void json_poll(std::string& out, const PollSample& poll) {
    out += "{\"from\":";
    json_float(out, poll.window.from);
    out += ",\"to\":";
    json_float(out, poll.window.to);
    out += ",\"fired\":[";
    for (std::size_t i = 0; i < poll.fired.size(); ++i) {
        if (i > 0) out += ',';
        out += "{\"text\":";
        json_string(out, poll.fired[i].text);
        out += ",\"offset\":";
        json_float(out, poll.fired[i].offset);
        out += '}';
    }
    out += ']';
    if (poll.error) json_error(out, *poll.error);
    out += '}';
}

}  // namespace

bool render_json_clip(BufferedOutput& out, const ClipStream& clip, const SampleReport& report,
                      bool first_clip) {
    const ClipSample& header = clip.header;
    std::string& text = out.text();
    if (!first_clip) text += ',';
    text += "{\"name\":";
    json_string(text, header.name);
    text += ",\"loop\":";
    text += header.loop ? "true" : "false";
    text += ",\"samples\":[";
    bool first_sample = true;
    const bool read = clip.for_each_time(TimeParts::all, [&](const TimeSample& sample) {
        if (!first_sample) text += ',';
        first_sample = false;
        json_sample(text, sample, report);
        return out.keep_going();
    });
    if (!read) return false;
    text += ']';
    if (report.with_events) {
        text += ",\"events\":[";
        for (std::size_t i = 0; i < header.polls.size(); ++i) {
            if (i > 0) text += ',';
            json_poll(text, header.polls[i]);
        }
        text += ']';
    }
    if (header.error) json_error(text, *header.error);
    text += '}';
    return true;
}

}  // namespace armlint::render
