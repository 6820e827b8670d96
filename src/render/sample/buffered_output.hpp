// The sample renderers' side of a TextOutput: text is gathered in a buffer and handed on in
// pieces of about kChunk bytes, so that a streamed document costs one write per chunk and never
// more memory than a chunk (internal to src/render/sample).
#pragma once

#include <cstddef>
#include <string>

#include "armlint/sample_report.hpp"

namespace armlint::render {

class BufferedOutput {
  public:
    explicit BufferedOutput(TextOutput& out) : out_(out) {}
    BufferedOutput(const BufferedOutput&) = delete;
    BufferedOutput& operator=(const BufferedOutput&) = delete;

    std::string& text() { return buffer_; }

    // Called once per time sample: hands a full buffer on, and now and then (a walk may write
    // nothing for a long time) asks whether anybody still reads. False: stop.
    bool keep_going();
    // Hands on whatever is buffered. False: nobody reads any more.
    bool flush();

  private:
    static constexpr std::size_t kChunk = 64 * 1024;
    static constexpr std::size_t kCheckEvery = 1024;  // samples between still_read() checks
    TextOutput& out_;
    std::string buffer_;
    std::size_t since_check_ = 0;
};

// A TextOutput that keeps the whole document (the in-memory renderers and the tests).
class StringOutput : public TextOutput {
  public:
    explicit StringOutput(std::string& into) : into_(into) {}
    bool write(std::string_view text) override {
        into_ += text;
        return true;
    }

  private:
    std::string& into_;
};

// One clip of each format, as render_sample_clip dispatches it.
bool render_table_clip(BufferedOutput& out, const ClipStream& clip, const SampleReport& header);
bool render_csv_clip(BufferedOutput& out, const ClipStream& clip);
bool render_json_clip(BufferedOutput& out, const ClipStream& clip, const SampleReport& header,
                      bool first_clip);

}  // namespace armlint::render
