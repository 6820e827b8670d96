// `armlint sample ASM` output. Table: the state, what it plays, the clip time of each ASM time,
// the played armature clip exactly as `armlint sample ARMATURE --at <clip times>` prints it, and
// the state's events with what Forge does with each. CSV: the armature sample's columns, with
// rows for the state (clip "state:NAME") before the armature clip's rows. JSON: one line,
//   {"file":…,"state":…,"plays":"loc@clip" or null,"model_missing":…,"times":[{"t":…,
//    "clip_time":… or null}],"armature":{the armature sample document} or null,
//    "events":[{"from":…,"to":…,"fired":[{"text":…,"offset":…,"effect":…,"target":…}],
//    "state_after":…}]}
// with "error":{"kind":…,"message":…} on whatever failed, as in the armature sample. A state
// that blends (slerp) has "plays":null, "armature":null and a "blend" member instead
// (state_blend.hpp); its CSV rows are the joints' matrix entries.
#include <utility>

#include "armlint/float_format.hpp"
#include "armlint/state_sample_report.hpp"
#include "armlint/utf8.hpp"
#include "render/sample/buffered_output.hpp"
#include "render/sample/json_pieces.hpp"
#include "render/sample/state_blend.hpp"
#include "render/sample/text_table.hpp"
#include "report/escape.hpp"

namespace armlint {

namespace {

// "transition to closed", "transition to closed throws": the effect in words, for the table and
// the CSV (JSON keeps the effect's name and the target apart).
std::string effect_text(const StateEvent& event) {
    const std::string to = "transition to " + printable(event.target);
    if (event.target.empty()) return std::string(state_event_effect_name(event.effect));
    switch (event.effect) {
        case StateEvent::Effect::transition:
            return to;
        case StateEvent::Effect::failed:
            return to + " throws";
        default:
            return std::string(state_event_effect_name(event.effect)) + " (" + to + ")";
    }
}

std::string plays_line(const StateSampleReport& report) {
    if (!report.reference.empty()) {
        std::string line = printable(report.reference);
        if (report.model_missing) line += ", which Forge does not find: it plays the identity clip";
        return line;
    }
    if (report.blend) {
        return "a slerp blend (both sides at input(t), each joint's TRSRTransformation "
               "slerped by clamp(progress(t), 0, 1))";
    }
    for (const StateTimeSample& t : report.times) {
        if (!t.error) return "the identity clip (#identity: no motion, no events)";
    }
    return "unknown: no time evaluated";
}

std::string render_times(const StateSampleReport& report) {
    TextTable table;
    table.columns = {{"t", true}, {"clip time", true}};
    for (const StateTimeSample& t : report.times) {
        std::string cell = t.clip_time ? format_float(*t.clip_time) : "-";
        if (t.error) cell = "error";
        table.rows.push_back({format_float(t.t), cell});
    }
    return "times\n" + render_text_table(table, 1, report.table_width);
}

std::string render_events(const StateSampleReport& report) {
    TextTable table;
    table.columns = {
        {"from", true}, {"to", true}, {"event", false}, {"offset", true}, {"effect", false}};
    for (const StatePollSample& p : report.polls) {
        const std::string from = format_float(p.window.from);
        const std::string to = format_float(p.window.to);
        if (p.poll.events.empty()) {
            table.rows.push_back({from, to, p.poll.error ? "error" : "(none)", "", ""});
        }
        for (std::size_t i = 0; i < p.poll.events.size(); ++i) {
            const StateEvent& e = p.poll.events[i];
            table.rows.push_back({i == 0 ? from : "", i == 0 ? to : "", printable(e.event.text),
                                  format_float(e.event.offset), effect_text(e)});
        }
    }
    return "state events\n" + render_text_table(table, 2, report.table_width);
}

// The errors (and, under "notes", what armlint does not evaluate) with where they happened.
std::string render_state_errors(const StateSampleReport& report) {
    std::string errors, notes;
    auto add = [&](const EvalError& error, const std::string& where) {
        std::string& into = error.kind == EvalErrorKind::not_evaluated ? notes : errors;
        into += "  " + where + ": " + printable(error.message()) + "\n";
    };
    for (const StateTimeSample& t : report.times) {
        if (t.error) add(*t.error, "t=" + format_float(t.t));
    }
    for (const StatePollSample& p : report.polls) {
        if (!p.poll.error) continue;
        add(*p.poll.error,
            "poll " + format_float(p.window.from) + ".." + format_float(p.window.to));
    }
    std::string out = errors.empty() ? "" : "state errors\n" + errors;
    if (!notes.empty()) out += (out.empty() ? "notes\n" : "\nnotes\n") + notes;
    return out;
}

std::string render_table(const StateSampleReport& report) {
    std::string out = "file: " + printable(report.file) + "\n";
    out += "state: " + printable(report.state) + "\n";
    out += "plays: " + plays_line(report) + "\n\n";
    out += render_times(report);
    if (report.armature) {
        out += '\n';
        out += render_sample(*report.armature, SampleFormat::table);
    }
    if (report.blend) {
        out += '\n';
        out += render_blend_table(report);
    }
    if (report.with_events) {
        out += '\n';
        out += render_events(report);
    }
    std::string errors = render_state_errors(report);
    if (!errors.empty()) {
        out += '\n';
        out += errors;
    }
    return out;
}

void json_times(std::string& out, const StateSampleReport& report) {
    out += ",\"times\":[";
    for (std::size_t i = 0; i < report.times.size(); ++i) {
        const StateTimeSample& t = report.times[i];
        out += i == 0 ? "{\"t\":" : ",{\"t\":";
        append_float_json(out, t.t);
        out += ",\"clip_time\":";
        if (t.clip_time) {
            append_float_json(out, *t.clip_time);
        } else {
            out += "null";
        }
        if (t.error) json_error(out, *t.error);
        out += "}";
    }
    out += "]";
}

void json_poll(std::string& out, const StatePollSample& p) {
    out += "{\"from\":";
    append_float_json(out, p.window.from);
    out += ",\"to\":";
    append_float_json(out, p.window.to);
    out += ",\"fired\":[";
    for (std::size_t i = 0; i < p.poll.events.size(); ++i) {
        const StateEvent& e = p.poll.events[i];
        out += i == 0 ? "{\"text\":" : ",{\"text\":";
        json_string(out, e.event.text);
        out += ",\"offset\":";
        append_float_json(out, e.event.offset);
        out += ",\"effect\":";
        json_string(out, state_event_effect_name(e.effect));
        if (!e.target.empty()) {
            out += ",\"target\":";
            json_string(out, e.target);
        }
        out += "}";
    }
    out += "],\"state_after\":";
    json_string(out, p.poll.state_after);
    if (p.poll.error) json_error(out, *p.poll.error);
    out += "}";
}

std::string render_json(const StateSampleReport& report) {
    std::string out = "{\"file\":";
    json_string(out, report.file);
    out += ",\"state\":";
    json_string(out, report.state);
    out += ",\"plays\":";
    if (report.reference.empty()) {
        out += "null";
    } else {
        json_string(out, report.reference);
    }
    out += report.model_missing ? ",\"model_missing\":true" : ",\"model_missing\":false";
    json_times(out, report);
    out += ",\"armature\":";
    if (report.armature) {
        std::string armature = render_sample(*report.armature, SampleFormat::json);
        while (!armature.empty() && armature.back() == '\n')
            armature.pop_back();
        out += armature;
    } else {
        out += "null";
    }
    if (report.blend) render_blend_json(out, report);
    if (report.with_events) {
        out += ",\"events\":[";
        for (std::size_t i = 0; i < report.polls.size(); ++i) {
            if (i > 0) out += ",";
            json_poll(out, report.polls[i]);
        }
        out += "]";
    }
    return out + "}\n";
}

void csv_row(std::string& out, std::string_view clip, std::string_view t, std::string_view subject,
             std::string_view field, std::string_view value) {
    out += csv_field(clip) + "," + csv_field(t) + "," + csv_field(subject) + "," +
           csv_field(field) + "," + csv_field(value) + "\n";
}

std::string render_csv(const StateSampleReport& report) {
    std::string out = "clip,t,joint,variable,value\n";
    const std::string clip = "state:" + report.state;
    for (const StateTimeSample& t : report.times) {
        const std::string at = format_float(t.t);
        if (t.error) {
            csv_row(out, clip, at, "", "error", t.error->message());
        } else {
            csv_row(out, clip, at, "", "clip_time", t.clip_time ? format_float(*t.clip_time) : "");
        }
    }
    for (const StatePollSample& p : report.polls) {
        const std::string to = format_float(p.window.to);
        const std::string window = "[" + format_float(p.window.from) + ":" + to + "]";
        csv_row(out, clip, to, "poll" + window, "fired", std::to_string(p.poll.events.size()));
        for (const StateEvent& e : p.poll.events) {
            csv_row(out, clip, to, "event" + window, e.event.text, format_float(e.event.offset));
            csv_row(out, clip, to, "effect" + window, e.event.text, effect_text(e));
        }
        csv_row(out, clip, to, "poll" + window, "state_after", p.poll.state_after);
        if (p.poll.error) csv_row(out, clip, to, "poll" + window, "error", p.poll.error->message());
    }
    render_blend_csv(out, report);
    if (report.armature) {
        render::StringOutput into(out);
        for (const ClipSample& clip : report.armature->clips)
            render_sample_clip(into, stored_clip(clip), *report.armature, SampleFormat::csv, false);
    }
    return out;
}

}  // namespace

std::string render_state_sample(const StateSampleReport& report, SampleFormat format) {
    switch (format) {
        case SampleFormat::csv:
            return render_csv(report);
        case SampleFormat::json:
            return render_json(report);
        case SampleFormat::table:
            break;
    }
    return render_table(report);
}

}  // namespace armlint
