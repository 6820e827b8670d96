// `armlint sample` streams: a clip's times are made one at a time, given to a sink that can stop
// them, and rendered as they come, with the same bytes as the whole document rendered at once.
// The armature: joint "lid" animated by two clips, "open" (offset_y linear [0, 1] and a
// looping nearest scale, so two variables) and "bad" (a one-sample linear angle: samples[-1]
// throws at every time), with a poll window that fires "!sound".
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "armlint/sample_report.hpp"

namespace armlint {
namespace {

Armature lid_armature() {
    Armature armature;
    armature.joints = {Joint{"lid", {JointElement{0, {1}}}},
                       Joint{"latch", {JointElement{1, {1}}}}};
    Track open_track{Variable::offset_y, Interpolation::linear, {0, 1}};
    Track scale_track{Variable::scale, Interpolation::nearest, {1, 2, 1.5f}};
    Track bad_track{Variable::angle, Interpolation::linear, {45}};
    armature.clips = {
        Clip{"open",
             false,
             {JointClip{"lid", {open_track, scale_track}}, JointClip{"latch", {scale_track}}},
             {{0.5f, "!sound"}}},
        Clip{"bad", false, {JointClip{"lid", {bad_track}}, JointClip{"latch", {open_track}}}, {}},
    };
    return armature;
}

// Counts the writes and stops reading after `writes_read` of them (or, for still_read, after
// `checks_read` checks).
class StoppingOutput : public TextOutput {
  public:
    StoppingOutput(std::size_t writes_read, std::size_t checks_read)
        : writes_read_(writes_read), checks_read_(checks_read) {}
    bool write(std::string_view text) override {
        text_ += text;
        return ++writes_ <= writes_read_;
    }
    bool still_read() override { return ++checks_ <= checks_read_; }
    const std::string& text() const { return text_; }

  private:
    std::size_t writes_read_, checks_read_;
    std::size_t writes_ = 0, checks_ = 0;
    std::string text_;
};

// The stream of `clip`, counting the times it makes.
ClipStream counted(const ClipStream& clip, std::size_t& made) {
    return {clip.header, [&clip, &made](TimeParts parts, const TimeSampleSink& sink) {
                return clip.for_each_time(parts, [&](const TimeSample& sample) {
                    ++made;
                    return sink(sample);
                });
            }};
}

TEST(SampleStream, TimesComeOneByOneAndTheSinkCanStopThem) {
    const Armature armature = lid_armature();
    SampleRequest request;
    request.steps = kMaxSampleSteps;  // no list of 16 million times is made
    const ClipStream clip = stream_clip(armature, "open", request);
    std::vector<float> seen;
    const bool finished = clip.for_each_time(TimeParts::all, [&](const TimeSample& sample) {
        seen.push_back(sample.t);
        return seen.size() < 3;
    });
    EXPECT_FALSE(finished);
    ASSERT_EQ(seen.size(), 3u);  // the third sample said stop: no fourth was made
    EXPECT_EQ(seen[1], 1.0f / static_cast<float>(kMaxSampleSteps));
    EXPECT_EQ(seen[2], 2.0f / static_cast<float>(kMaxSampleSteps));
    // Each walk starts again at the first time.
    std::size_t second_walk = 0;
    clip.for_each_time(TimeParts::all, [&](const TimeSample& sample) {
        EXPECT_EQ(sample.t, 0.0f);
        return ++second_walk < 1;
    });
    EXPECT_EQ(second_walk, 1u);
}

TEST(SampleStream, StepsAreTheTimesTheListUsedToHold) {
    SampleRequest request;
    request.steps = 7;
    ASSERT_EQ(request_time_count(request), 7u);
    for (int i = 0; i < 7; ++i)
        EXPECT_EQ(request_time(request, static_cast<std::size_t>(i)),
                  static_cast<float>(i) / static_cast<float>(7));
    request.times = {0.5f, -1};  // --at wins over the steps
    ASSERT_EQ(request_time_count(request), 2u);
    EXPECT_EQ(request_time(request, 1), -1.0f);
}

// Every format, streamed clip by clip from the evaluator, is byte for byte the document
// rendered from the whole report, however narrow the table (split into column groups) and with
// every optional part and an erroring clip.
TEST(SampleStream, StreamedDocumentsEqualTheWholeOnes) {
    const Armature armature = lid_armature();
    SampleRequest request;
    request.steps = 6;
    request.with_matrix = true;
    request.with_elements = true;
    request.poll_windows = {{0.4f, 0.6f}, {0.9f, 0.1f}};
    for (std::size_t width : {100u, 30u, 8u}) {
        SampleReport whole = sample_armature(armature, "lid.json", request);
        whole.table_width = width;
        for (SampleFormat format : {SampleFormat::table, SampleFormat::csv, SampleFormat::json}) {
            std::string streamed;
            render_sample_begin(streamed, whole, format);
            StoppingOutput out(1000, 1000);
            bool first = true;
            for (const char* name : {"open", "bad"}) {
                EXPECT_TRUE(render_sample_clip(out, stream_clip(armature, name, request), whole,
                                               format, first));
                first = false;
            }
            streamed += out.text();
            render_sample_end(streamed, format);
            EXPECT_EQ(streamed, render_sample(whole, format))
                << "format " << static_cast<int>(format) << ", width " << width;
        }
    }
    SampleReport narrow = sample_armature(armature, "lid.json", request);
    narrow.table_width = 8;
    // The narrow table is split: its header line comes once per column group.
    const std::string table = render_sample(narrow, SampleFormat::table);
    std::size_t headers = 0;
    std::istringstream lines(table);
    for (std::string line; std::getline(lines, line);) {
        line.erase(0, line.find_first_not_of(' '));
        if (line.rfind("t  ", 0) == 0) ++headers;
    }
    EXPECT_GE(headers, 4u) << table;  // open: lid twice, latch once; bad: latch once, lid once
}

// A reader that goes away ends the clip: no more times are made than the writes it took, in
// every format; the table notices it in its measuring walk, which writes nothing.
TEST(SampleStream, AReaderThatStopsEndsTheEvaluation) {
    const Armature armature = lid_armature();
    SampleRequest request;
    request.steps = 1'000'000;
    SampleReport header;
    header.file = "lid.json";
    for (SampleFormat format : {SampleFormat::csv, SampleFormat::json}) {
        const ClipStream clip = stream_clip(armature, "open", request);
        std::size_t made = 0;
        StoppingOutput out(0, 1000);
        EXPECT_FALSE(render_sample_clip(out, counted(clip, made), header, format, true));
        EXPECT_GT(made, 0u);
        EXPECT_LT(made, 10'000u) << static_cast<int>(format);  // one 64 KiB chunk's worth
    }
    const ClipStream clip = stream_clip(armature, "open", request);
    std::size_t made = 0;
    StoppingOutput out(1000, 0);  // writes go through, but nobody is there at the first check
    EXPECT_FALSE(render_sample_clip(out, counted(clip, made), header, SampleFormat::table, true));
    EXPECT_LE(made, 1024u);
    EXPECT_EQ(out.text(), "\nclip 'open' (non-looping)\n");  // sent before measuring
}

// The table's errors section lists every time a message was met, from one more walk.
TEST(SampleStream, TableErrorsListEveryTimeOfAStreamedClip) {
    const Armature armature = lid_armature();
    SampleRequest request;
    request.steps = 3;
    SampleReport header;
    header.file = "lid.json";
    StoppingOutput out(1000, 1000);
    ASSERT_TRUE(render_sample_clip(out, stream_clip(armature, "bad", request), header,
                                   SampleFormat::table, true));
    EXPECT_NE(out.text().find("\nerrors\n  t=0, t=0.33333334, t=0.6666667: clip 'bad', joint "
                              "'lid', variable angle: samples[-1] does not exist"),
              std::string::npos)
        << out.text();
}

}  // namespace
}  // namespace armlint
