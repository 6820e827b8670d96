// `armlint sample --format csv`: long format, one value per row, RFC 4180 quoting. The header
// is the contract `clip,t,joint,variable,value`; other record kinds reuse the five columns:
//
// record     t            joint                  variable               value
// variable   time         joint name             variable name          sampled value
// matrix     time         joint name             m<row><column>         matrix entry (16 rows)
// element    time         element[<index>]       m<row><column>         blended entry (16 rows)
//                                                or "untransformed"     (empty)
// poll       poll's `to`  poll[<from>:<to>]      "fired"                number of events fired
// event      poll's `to`  event[<from>:<to>]     event text             offset (newest first)
// error      time / `to`  joint, element[i] or   "error"                message
//                         poll[<from>:<to>]
//
// A clip-level error (init failure) is one error row with empty t and joint.
// Floats are shortest round-trip; non-finite ones are NaN, Infinity, -Infinity.
#include <fmt/format.h>

#include "armlint/float_format.hpp"
#include "armlint/sample_report.hpp"
#include "render/sample/buffered_output.hpp"
#include "report/escape.hpp"

namespace armlint::render {

namespace {

void add_row(std::string& out, std::string_view clip, std::string_view t, std::string_view subject,
             std::string_view field, std::string_view value) {
    out += csv_field(clip) + "," + csv_field(t) + "," + csv_field(subject) + "," +
           csv_field(field) + "," + csv_field(value) + "\n";
}

std::string entry_name(std::size_t i) {
    return fmt::format("m{}{}", i / 4, i % 4);
}

void add_matrix(std::string& out, std::string_view clip, std::string_view t,
                std::string_view subject, const Matrix4& m) {
    for (std::size_t i = 0; i < m.size(); ++i) {
        add_row(out, clip, t, subject, entry_name(i), format_float(m[i]));
    }
}

void add_error(std::string& out, std::string_view clip, std::string_view t,
               std::string_view subject, const EvalError& error) {
    add_row(out, clip, t, subject, "error", error.message());
}

void add_sample(std::string& out, const std::string& clip, const TimeSample& sample) {
    std::string t = format_float(sample.t);
    for (const JointSample& joint : sample.joints) {
        if (joint.error) add_error(out, clip, t, joint.joint, *joint.error);
        for (const VariableValue& v : joint.variables) {
            add_row(out, clip, t, joint.joint, variable_name(v.variable), format_float(v.value));
        }
        if (joint.matrix) add_matrix(out, clip, t, joint.joint, *joint.matrix);
    }
    for (const ElementSample& element : sample.elements) {
        std::string index = fmt::format("element[{}]", element.index);
        if (element.error) {
            add_error(out, clip, t, index, *element.error);
        } else if (element.matrix) {
            add_matrix(out, clip, t, index, *element.matrix);
        } else {
            add_row(out, clip, t, index, "untransformed", "");
        }
    }
}

void add_poll(std::string& out, const std::string& clip, const PollSample& poll) {
    const std::string to = format_float(poll.window.to);
    const std::string window = fmt::format("{}:{}", format_float(poll.window.from), to);
    if (poll.error) {
        add_error(out, clip, to, "poll[" + window + "]", *poll.error);
        return;
    }
    add_row(out, clip, to, "poll[" + window + "]", "fired", std::to_string(poll.fired.size()));
    for (const FiredEvent& event : poll.fired) {
        add_row(out, clip, to, "event[" + window + "]", event.text, format_float(event.offset));
    }
}

}  // namespace

bool render_csv_clip(BufferedOutput& out, const ClipStream& clip) {
    const ClipSample& header = clip.header;
    if (header.error) add_error(out.text(), header.name, "", "", *header.error);
    const bool read = clip.for_each_time(TimeParts::all, [&](const TimeSample& sample) {
        add_sample(out.text(), header.name, sample);
        return out.keep_going();
    });
    if (!read) return false;
    for (const PollSample& poll : header.polls)
        add_poll(out.text(), header.name, poll);
    return true;
}

}  // namespace armlint::render
