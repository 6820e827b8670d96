// `armlint sample --format table`: per clip, one row per time and one column per animated
// joint variable ("joint.variable"), split to stay within the report's table width; then
// optional tables of joint matrices, element matrices and poll results, and the errors met on
// the way. Names and event texts come from the file: they are printed escaped (printable()), so
// a newline in one cannot break a row.
#include <utility>

#include "armlint/float_format.hpp"
#include "armlint/sample_report.hpp"
#include "armlint/utf8.hpp"
#include "text_table.hpp"

namespace armlint {

namespace {

struct VariableColumn {
    std::size_t joint_slot = 0;
    std::optional<Variable> variable;  // none: the joint never evaluated, one "error" column
};

// Columns come from the first time the joint evaluated; a joint that always failed gets one.
std::vector<VariableColumn> variable_columns(const ClipSample& clip) {
    std::vector<VariableColumn> columns;
    if (clip.samples.empty()) return columns;
    for (std::size_t slot = 0; slot < clip.samples.front().joints.size(); ++slot) {
        const JointSample* evaluated = nullptr;
        for (const TimeSample& sample : clip.samples) {
            if (!sample.joints[slot].error) evaluated = &sample.joints[slot];
            if (evaluated != nullptr) break;
        }
        if (evaluated == nullptr) {
            columns.push_back({slot, std::nullopt});
            continue;
        }
        for (const VariableValue& v : evaluated->variables)
            columns.push_back({slot, v.variable});
    }
    return columns;
}

std::string variable_cell(const JointSample& joint, const VariableColumn& column) {
    if (joint.error || !column.variable) return "error";
    for (const VariableValue& v : joint.variables) {
        if (v.variable == *column.variable) return format_float(v.value);
    }
    return "";
}

std::string render_variables(const ClipSample& clip, std::size_t width) {
    std::vector<VariableColumn> columns = variable_columns(clip);
    TextTable table;
    table.columns.push_back({"t", true});
    for (const VariableColumn& column : columns) {
        const std::string joint = printable(clip.samples.front().joints[column.joint_slot].joint);
        table.columns.push_back(
            {column.variable ? joint + "." + std::string(variable_name(*column.variable)) : joint,
             true});
    }
    for (const TimeSample& sample : clip.samples) {
        std::vector<std::string> row = {format_float(sample.t)};
        for (const VariableColumn& column : columns) {
            row.push_back(variable_cell(sample.joints[column.joint_slot], column));
        }
        table.rows.push_back(std::move(row));
    }
    return render_text_table(table, 1, width);
}

TextTable matrix_table(const std::string& subject_header) {
    TextTable table;
    table.columns = {{"t", true},    {subject_header, false},
                     {"row", false}, {"c0", true},
                     {"c1", true},   {"c2", true},
                     {"c3", true}};
    return table;
}

// Four rows per matrix; the time and subject only on the first.
void add_matrix_rows(TextTable& table, const std::string& t, const std::string& subject,
                     const Matrix4& m) {
    for (std::size_t row = 0; row < 4; ++row) {
        std::vector<std::string> cells = {row == 0 ? t : "", row == 0 ? subject : "",
                                          std::to_string(row)};
        for (std::size_t column = 0; column < 4; ++column) {
            cells.push_back(format_float(m[row * 4 + column]));
        }
        table.rows.push_back(std::move(cells));
    }
}

std::string render_joint_matrices(const ClipSample& clip, std::size_t width) {
    TextTable table = matrix_table("joint");
    for (const TimeSample& sample : clip.samples) {
        for (const JointSample& joint : sample.joints) {
            std::string t = format_float(sample.t);
            if (joint.matrix) {
                add_matrix_rows(table, t, printable(joint.joint), *joint.matrix);
            } else {
                table.rows.push_back({t, printable(joint.joint), "error", "", "", "", ""});
            }
        }
    }
    return "matrices\n" + render_text_table(table, 3, width);
}

std::string render_element_matrices(const ClipSample& clip, std::size_t width) {
    TextTable table = matrix_table("element");
    for (const TimeSample& sample : clip.samples) {
        for (const ElementSample& element : sample.elements) {
            std::string t = format_float(sample.t);
            std::string index = std::to_string(element.index);
            if (element.matrix) {
                add_matrix_rows(table, t, index, *element.matrix);
            } else {
                table.rows.push_back(
                    {t, index, element.error ? "error" : "untransformed", "", "", "", ""});
            }
        }
    }
    return "elements\n" + render_text_table(table, 3, width);
}

std::string render_polls(const ClipSample& clip, std::size_t width) {
    TextTable table;
    table.columns = {{"from", true}, {"to", true}, {"event", false}, {"offset", true}};
    for (const PollSample& poll : clip.polls) {
        std::string from = format_float(poll.window.from);
        std::string to = format_float(poll.window.to);
        if (poll.error || poll.fired.empty()) {
            table.rows.push_back({from, to, poll.error ? "error" : "(none)", ""});
        }
        for (std::size_t i = 0; i < poll.fired.size(); ++i) {
            table.rows.push_back({i == 0 ? from : "", i == 0 ? to : "",
                                  printable(poll.fired[i].text),
                                  format_float(poll.fired[i].offset)});
        }
    }
    return "events\n" + render_text_table(table, 4, width);
}

// Every distinct error message once, with the times (or poll windows) where it happened.
std::string render_errors(const ClipSample& clip) {
    std::vector<std::pair<std::string, std::string>> seen;  // message, where
    auto note = [&seen](const EvalError& error, const std::string& where) {
        std::string message = printable(error.message());
        for (auto& [known, places] : seen) {
            if (known == message) {
                places += ", " + where;
                return;
            }
        }
        seen.emplace_back(message, where);
    };
    for (const TimeSample& sample : clip.samples) {
        std::string where = "t=" + format_float(sample.t);
        for (const JointSample& joint : sample.joints) {
            if (joint.error) note(*joint.error, where);
        }
        for (const ElementSample& element : sample.elements) {
            if (element.error) note(*element.error, where);
        }
    }
    for (const PollSample& poll : clip.polls) {
        if (poll.error) {
            note(*poll.error,
                 "poll " + format_float(poll.window.from) + ".." + format_float(poll.window.to));
        }
    }
    if (seen.empty()) return "";
    std::string out = "errors\n";
    for (const auto& [message, places] : seen)
        out += "  " + places + ": " + message + "\n";
    return out;
}

std::string render_clip(const ClipSample& clip, const SampleReport& report) {
    const std::size_t width = report.table_width;
    std::string out =
        "clip '" + printable(clip.name) + "' (" + (clip.loop ? "looping" : "non-looping") + ")\n";
    if (clip.error) return out + "error: " + printable(clip.error->message()) + "\n";
    out += render_variables(clip, width);
    // Sections are appended, not concatenated: GCC 12 -Wrestrict misfires on "\n" + string.
    auto add_section = [&out](const std::string& section) {
        out += '\n';
        out += section;
    };
    if (report.with_matrix) add_section(render_joint_matrices(clip, width));
    if (report.with_elements) add_section(render_element_matrices(clip, width));
    if (report.with_events) add_section(render_polls(clip, width));
    std::string errors = render_errors(clip);
    if (!errors.empty()) add_section(errors);
    return out;
}

}  // namespace

void render_sample_table_piece(std::string& out, const SampleReport& report, SamplePiece piece) {
    if (piece == SamplePiece::begin) out += "file: " + printable(report.file) + "\n";
    if (piece != SamplePiece::clips) return;
    for (const ClipSample& clip : report.clips) {
        out += '\n';
        out += render_clip(clip, report);
    }
}

std::string render_sample_table(const SampleReport& report) {
    std::string out;
    for (SamplePiece piece : {SamplePiece::begin, SamplePiece::clips, SamplePiece::end}) {
        render_sample_table_piece(out, report, piece);
    }
    return out;
}

}  // namespace armlint
