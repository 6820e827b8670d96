// The sample document of each format, whole or in pieces (sample_report.hpp).
#include "armlint/sample_report.hpp"

#include "armlint/utf8.hpp"
#include "render/sample/buffered_output.hpp"
#include "report/escape.hpp"

namespace armlint {

namespace render {

bool BufferedOutput::keep_going() {
    if (buffer_.size() >= kChunk) return flush();
    if (++since_check_ < kCheckEvery) return true;
    since_check_ = 0;
    return out_.still_read();
}

bool BufferedOutput::flush() {
    since_check_ = 0;
    if (buffer_.empty()) return true;
    const bool read = out_.write(buffer_);
    buffer_.clear();
    return read;
}

}  // namespace render

void render_sample_begin(std::string& out, const SampleReport& header, SampleFormat format) {
    switch (format) {
        case SampleFormat::table:
            out += "file: " + printable(header.file) + "\n";
            return;
        case SampleFormat::csv:
            out += "clip,t,joint,variable,value\n";
            return;
        case SampleFormat::json:
            out += "{\"file\":";
            json_string(out, header.file);
            out += ",\"clips\":[";
            return;
    }
}

bool render_sample_clip(TextOutput& out, const ClipStream& clip, const SampleReport& header,
                        SampleFormat format, bool first_clip) {
    render::BufferedOutput buffered(out);
    bool read = true;
    switch (format) {
        case SampleFormat::table:
            read = render::render_table_clip(buffered, clip, header);
            break;
        case SampleFormat::csv:
            read = render::render_csv_clip(buffered, clip);
            break;
        case SampleFormat::json:
            read = render::render_json_clip(buffered, clip, header, first_clip);
            break;
    }
    return read && buffered.flush();
}

void render_sample_end(std::string& out, SampleFormat format) {
    if (format == SampleFormat::json) out += "]}\n";
}

namespace {

std::string render_whole(const SampleReport& report, SampleFormat format) {
    std::string out;
    render_sample_begin(out, report, format);
    render::StringOutput into(out);
    bool first = true;
    for (const ClipSample& clip : report.clips) {
        render_sample_clip(into, stored_clip(clip), report, format, first);
        first = false;
    }
    render_sample_end(out, format);
    return out;
}

}  // namespace

std::string render_sample(const SampleReport& report, SampleFormat format) {
    return render_whole(report, format);
}

std::string render_sample_table(const SampleReport& report) {
    return render_whole(report, SampleFormat::table);
}

std::string render_sample_csv(const SampleReport& report) {
    return render_whole(report, SampleFormat::csv);
}

std::string render_sample_json(const SampleReport& report) {
    return render_whole(report, SampleFormat::json);
}

}  // namespace armlint
