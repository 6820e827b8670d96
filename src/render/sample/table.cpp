// `armlint sample --format table`: per clip, one row per time and one column per animated
// joint variable ("joint.variable"), split to stay within the report's table width; then
// optional tables of joint matrices, element matrices and poll results, and the errors met on
// the way. Names and event texts come from the file: they are printed escaped (printable()), so
// a newline in one cannot break a row.
//
// A column is as wide as its widest cell, which the last time may set, and a table too wide for
// the terminal is printed once per column group: so the times are walked once to measure the
// columns (ClipLayout, which keeps widths, not rows) and once more for each group printed. The
// clip's times are evaluated again on each walk instead of held, which keeps the memory of a
// million steps as small as that of eight.
#include <algorithm>
#include <array>
#include <functional>
#include <utility>

#include "armlint/float_format.hpp"
#include "armlint/sample_report.hpp"
#include "armlint/utf8.hpp"
#include "render/sample/buffered_output.hpp"
#include "render/sample/text_table.hpp"

namespace armlint::render {

namespace {

using Row = std::vector<std::string>;

struct JointSlot {
    std::string name;  // printable
    // The variables of the first time the joint evaluated: its columns. None: it never did,
    // and it gets one "error" column.
    std::optional<std::vector<Variable>> variables;
    bool any_error = false;
    std::array<std::size_t, kVariableCount> value_widths{};  // widest value of each variable
};

struct VariableColumn {
    std::size_t joint_slot = 0;
    std::optional<Variable> variable;  // none: the joint never evaluated, one "error" column
};

// What the measuring walk learns: the columns and their widths, and the distinct errors.
struct ClipLayout {
    std::vector<JointSlot> slots;  // the joints of every time, in joint_clips order
    std::size_t time_width = 0;    // widest time; 0 without times
    std::vector<std::size_t> joint_matrix_widths;
    std::vector<std::size_t> element_widths;
    std::vector<std::string> time_errors;  // printable messages, first met first
};

std::vector<TextColumn> matrix_columns(const std::string& subject_header) {
    return {{"t", true},    {subject_header, false},
            {"row", false}, {"c0", true},
            {"c1", true},   {"c2", true},
            {"c3", true}};
}

// Four rows per matrix; the time and subject only on the first.
void add_matrix_rows(std::vector<Row>& rows, const std::string& t, const std::string& subject,
                     const Matrix4& m) {
    for (std::size_t row = 0; row < 4; ++row) {
        Row cells = {row == 0 ? t : "", row == 0 ? subject : "", std::to_string(row)};
        for (std::size_t column = 0; column < 4; ++column) {
            cells.push_back(format_float(m[row * 4 + column]));
        }
        rows.push_back(std::move(cells));
    }
}

void joint_matrix_rows(const TimeSample& sample, std::vector<Row>& rows) {
    const std::string t = format_float(sample.t);
    for (const JointSample& joint : sample.joints) {
        if (joint.matrix) {
            add_matrix_rows(rows, t, printable(joint.joint), *joint.matrix);
        } else {
            rows.push_back({t, printable(joint.joint), "error", "", "", "", ""});
        }
    }
}

void element_rows(const TimeSample& sample, std::vector<Row>& rows) {
    const std::string t = format_float(sample.t);
    for (const ElementSample& element : sample.elements) {
        const std::string index = std::to_string(element.index);
        if (element.matrix) {
            add_matrix_rows(rows, t, index, *element.matrix);
        } else {
            rows.push_back({t, index, element.error ? "error" : "untransformed", "", "", "", ""});
        }
    }
}

void widen_rows(std::vector<std::size_t>& widths,
                void (*rows_of)(const TimeSample&, std::vector<Row>&), const TimeSample& sample) {
    std::vector<Row> rows;
    rows_of(sample, rows);
    for (const Row& row : rows)
        widen(widths, row);
}

void note_error(std::vector<std::string>& messages, const EvalError& error) {
    std::string message = printable(error.message());
    if (std::find(messages.begin(), messages.end(), message) == messages.end())
        messages.push_back(std::move(message));
}

void measure_joints(ClipLayout& layout, const TimeSample& sample) {
    if (layout.slots.empty() && layout.time_width == 0) {
        for (const JointSample& joint : sample.joints)
            layout.slots.push_back({printable(joint.joint), std::nullopt, false, {}});
    }
    for (std::size_t i = 0; i < sample.joints.size() && i < layout.slots.size(); ++i) {
        const JointSample& joint = sample.joints[i];
        JointSlot& slot = layout.slots[i];
        if (joint.error) {
            slot.any_error = true;
            continue;
        }
        const bool first = !slot.variables;
        if (first) slot.variables.emplace();
        for (const VariableValue& v : joint.variables) {
            if (first) slot.variables->push_back(v.variable);
            std::size_t& width = slot.value_widths[static_cast<std::size_t>(v.variable)];
            width = std::max(width, display_width(format_float(v.value)));
        }
    }
}

bool measure(BufferedOutput& out, const ClipStream& clip, const SampleReport& report,
             ClipLayout& layout) {
    layout.joint_matrix_widths = header_widths(matrix_columns("joint"));
    layout.element_widths = header_widths(matrix_columns("element"));
    return clip.for_each_time(TimeParts::all, [&](const TimeSample& sample) {
        measure_joints(layout, sample);
        layout.time_width =
            std::max({layout.time_width, std::size_t{1}, display_width(format_float(sample.t))});
        if (report.with_matrix) widen_rows(layout.joint_matrix_widths, joint_matrix_rows, sample);
        if (report.with_elements) widen_rows(layout.element_widths, element_rows, sample);
        for (const JointSample& joint : sample.joints) {
            if (joint.error) note_error(layout.time_errors, *joint.error);
        }
        for (const ElementSample& element : sample.elements) {
            if (element.error) note_error(layout.time_errors, *element.error);
        }
        return out.keep_going();
    });
}

std::vector<VariableColumn> variable_columns(const ClipLayout& layout) {
    std::vector<VariableColumn> columns;
    for (std::size_t slot = 0; slot < layout.slots.size(); ++slot) {
        if (!layout.slots[slot].variables) {
            columns.push_back({slot, std::nullopt});
            continue;
        }
        for (Variable v : *layout.slots[slot].variables)
            columns.push_back({slot, v});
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

// A column is as wide as its header, its values and, when the joint ever failed, "error".
std::size_t variable_width(const ClipLayout& layout, const VariableColumn& column,
                           const std::string& header) {
    const JointSlot& slot = layout.slots[column.joint_slot];
    std::size_t width = std::max(display_width(header), slot.any_error ? std::size_t{5} : 0);
    if (column.variable) {
        width = std::max(width, slot.value_widths[static_cast<std::size_t>(*column.variable)]);
    }
    return width;
}

// The walks that print a table: its header, then the rows of every time, once per group.
bool print_table(BufferedOutput& out, const ClipStream& clip, TimeParts parts,
                 const std::vector<TextColumn>& columns, const std::vector<std::size_t>& widths,
                 std::size_t key_columns, std::size_t max_width,
                 const std::function<void(const TimeSample&, std::vector<Row>&)>& rows_of) {
    const Row headers = header_cells(columns);
    bool first_group = true;
    for (const auto& shown : column_groups(widths, key_columns, max_width)) {
        if (!first_group) out.text() += '\n';
        first_group = false;
        out.text() += table_line(columns, widths, shown, headers);
        std::vector<Row> rows;
        const bool read = clip.for_each_time(parts, [&](const TimeSample& sample) {
            rows.clear();
            rows_of(sample, rows);
            for (const Row& row : rows)
                out.text() += table_line(columns, widths, shown, row);
            return out.keep_going();
        });
        if (!read) return false;
    }
    return true;
}

bool print_variables(BufferedOutput& out, const ClipStream& clip, const ClipLayout& layout,
                     std::size_t max_width) {
    const std::vector<VariableColumn> variables = variable_columns(layout);
    std::vector<TextColumn> columns = {{"t", true}};
    std::vector<std::size_t> widths = {std::max<std::size_t>(1, layout.time_width)};
    for (const VariableColumn& column : variables) {
        const std::string& joint = layout.slots[column.joint_slot].name;
        std::string header =
            column.variable ? joint + "." + std::string(variable_name(*column.variable)) : joint;
        widths.push_back(variable_width(layout, column, header));
        columns.push_back({std::move(header), true});
    }
    return print_table(
        out, clip, TimeParts::variables, columns, widths, 1, max_width,
        [&variables](const TimeSample& sample, std::vector<Row>& rows) {
            Row row = {format_float(sample.t)};
            for (const VariableColumn& column : variables)
                row.push_back(variable_cell(sample.joints[column.joint_slot], column));
            rows.push_back(std::move(row));
        });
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

// Every distinct error message once, with the times (or poll windows) where it happened: one
// more walk over the times for each message met at one.
bool print_errors(BufferedOutput& out, const ClipStream& clip, const ClipLayout& layout) {
    std::vector<std::string> messages = layout.time_errors;
    const std::size_t time_messages = messages.size();
    for (const PollSample& poll : clip.header.polls) {
        if (poll.error) note_error(messages, *poll.error);
    }
    if (messages.empty()) return true;
    out.text() += "\nerrors\n";
    for (std::size_t m = 0; m < messages.size(); ++m) {
        const std::string& message = messages[m];
        out.text() += "  ";
        bool first = true;
        auto place = [&](const EvalError& error, const std::string& where) {
            if (printable(error.message()) != message) return;
            out.text() += first ? where : ", " + where;
            first = false;
        };
        const bool read =
            m >= time_messages || clip.for_each_time(TimeParts::all, [&](const TimeSample& sample) {
                const std::string where = "t=" + format_float(sample.t);
                for (const JointSample& joint : sample.joints) {
                    if (joint.error) place(*joint.error, where);
                }
                for (const ElementSample& element : sample.elements) {
                    if (element.error) place(*element.error, where);
                }
                return out.keep_going();
            });
        if (!read) return false;
        for (const PollSample& poll : clip.header.polls) {
            if (poll.error) {
                place(*poll.error, "poll " + format_float(poll.window.from) + ".." +
                                       format_float(poll.window.to));
            }
        }
        out.text() += ": " + message + "\n";
    }
    return true;
}

}  // namespace

bool render_table_clip(BufferedOutput& out, const ClipStream& clip, const SampleReport& report) {
    const std::size_t width = report.table_width;
    const ClipSample& header = clip.header;
    out.text() += "\nclip '" + printable(header.name) + "' (" +
                  (header.loop ? "looping" : "non-looping") + ")\n";
    if (header.error) {
        out.text() += "error: " + printable(header.error->message()) + "\n";
        return true;
    }
    // The clip's name goes out before the measuring walk, which may take a while.
    ClipLayout layout;
    if (!out.flush() || !measure(out, clip, report, layout)) return false;
    if (!print_variables(out, clip, layout, width)) return false;
    if (report.with_matrix) {
        out.text() += "\nmatrices\n";
        if (!print_table(out, clip, TimeParts::all, matrix_columns("joint"),
                         layout.joint_matrix_widths, 3, width, joint_matrix_rows)) {
            return false;
        }
    }
    if (report.with_elements) {
        out.text() += "\nelements\n";
        if (!print_table(out, clip, TimeParts::all, matrix_columns("element"),
                         layout.element_widths, 3, width, element_rows)) {
            return false;
        }
    }
    if (report.with_events) {
        out.text() += '\n';
        out.text() += render_polls(header, width);
    }
    return print_errors(out, clip, layout);
}

}  // namespace armlint::render
