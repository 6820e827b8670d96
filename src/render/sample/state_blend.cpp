#include "render/sample/state_blend.hpp"

#include <fmt/format.h>

#include "armlint/float_format.hpp"
#include "armlint/utf8.hpp"
#include "render/sample/json_pieces.hpp"
#include "render/sample/text_table.hpp"
#include "report/escape.hpp"

namespace armlint {

std::string render_blend_table(const StateSampleReport& report) {
    TextTable table;
    table.columns = {{"t", true},  {"joint", false}, {"row", false}, {"c0", true},
                     {"c1", true}, {"c2", true},     {"c3", true}};
    for (const TimeSample& sample : report.blend_samples) {
        const std::string t = format_float(sample.t);
        for (const JointSample& joint : sample.joints) {
            if (!joint.matrix) {
                table.rows.push_back({t, printable(joint.joint), "error", "", "", "", ""});
                continue;
            }
            for (std::size_t row = 0; row < 4; ++row) {
                std::vector<std::string> cells = {
                    row == 0 ? t : "", row == 0 ? printable(joint.joint) : "", std::to_string(row)};
                for (std::size_t column = 0; column < 4; ++column)
                    cells.push_back(format_float((*joint.matrix)[row * 4 + column]));
                table.rows.push_back(std::move(cells));
            }
        }
    }
    if (table.rows.empty()) return "blend (slerp): no joint is animated\n";
    return "blend (slerp): each joint's transformation\n" +
           render_text_table(table, 3, report.table_width);
}

void render_blend_csv(std::string& out, const StateSampleReport& report) {
    const std::string clip = csv_field("state:" + report.state);
    for (const TimeSample& sample : report.blend_samples) {
        const std::string t = csv_field(format_float(sample.t));
        for (const JointSample& joint : sample.joints) {
            const std::string prefix = clip + "," + t + "," + csv_field(joint.joint) + ",";
            if (!joint.matrix) {
                out +=
                    prefix + "error," + csv_field(joint.error ? joint.error->message() : "") + "\n";
                continue;
            }
            for (std::size_t i = 0; i < 16; ++i) {
                out += prefix + fmt::format("m{}{}", i / 4, i % 4) + "," +
                       csv_field(format_float((*joint.matrix)[i])) + "\n";
            }
        }
    }
}

void render_blend_json(std::string& out, const StateSampleReport& report) {
    out += ",\"blend\":[";
    for (std::size_t s = 0; s < report.blend_samples.size(); ++s) {
        const TimeSample& sample = report.blend_samples[s];
        out += s == 0 ? "{\"t\":" : ",{\"t\":";
        append_float_json(out, sample.t);
        out += ",\"joints\":[";
        for (std::size_t j = 0; j < sample.joints.size(); ++j) {
            const JointSample& joint = sample.joints[j];
            out += j == 0 ? "{\"joint\":" : ",{\"joint\":";
            json_string(out, joint.joint);
            if (joint.matrix) {
                out += ",\"matrix\":";
                json_matrix(out, *joint.matrix);
            } else if (joint.error) {
                json_error(out, *joint.error);
            }
            out += "}";
        }
        out += "]}";
    }
    out += "]";
}

}  // namespace armlint
