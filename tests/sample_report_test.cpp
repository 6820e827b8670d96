// `armlint sample` results and their three renderings, on a small hand-made armature, plus
// the float formatter. The expected numbers are derived by hand:
//   clip "open" (non-looping), lid.offset_y linear [0, 1]:
//     t=0    -> 0; identity matrix whose translation column is -0 (identity shortcuts);
//               element 0 untransformed (its only joint is at identity)
//     t=0.25 -> 0.25; matrix = identity with m13 = 0.25 (T(0.5)·T(0,0.25,0)·T(-0.5)),
//               element 0 = that matrix (1·M, divided by weight 1)
//   poll (0.4, 0.6) fires "!sound" at 0.5 with offset 0.6f - 0.5f = 0.100000024
//   clip "bad", lid.angle linear [45], non-looping: samples[-1] throws at every time.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>

#include "armlint/float_format.hpp"
#include "armlint/sample_report.hpp"

namespace armlint {
namespace {

Armature lid_armature() {
    Armature armature;
    armature.joints = {Joint{"lid", {JointElement{0, {1}}}}};
    Track open_track{Variable::offset_y, Interpolation::linear, {0, 1}};
    Track bad_track{Variable::angle, Interpolation::linear, {45}};
    armature.clips = {
        Clip{"open", false, {JointClip{"lid", {open_track}}}, {{0.5f, "!sound"}}},
        Clip{"bad", false, {JointClip{"lid", {bad_track}}}, {}},
    };
    return armature;
}

SampleRequest full_request(std::vector<std::string> clips) {
    SampleRequest request;
    request.clips = std::move(clips);
    request.times = {0, 0.25f};
    request.with_matrix = true;
    request.with_elements = true;
    request.poll_windows = {{0.4f, 0.6f}};
    return request;
}

const std::string kBadMessage =
    "clip 'bad', joint 'lid', variable angle: samples[-1] does not exist (non-looping linear "
    "track of 1 sample): Forge throws ArrayIndexOutOfBoundsException on every evaluation";

// ---- float_format ----

TEST(FloatFormat, ShortestRoundTripAndJavaNames) {
    EXPECT_EQ(format_float(0.1f), "0.1");
    EXPECT_EQ(format_float(0.6f - 0.5f), "0.100000024");
    EXPECT_EQ(format_float(1.0f), "1");
    EXPECT_EQ(format_float(1e-7f), "1e-07");
    EXPECT_EQ(format_float(16777216.0f), "16777216");
    EXPECT_EQ(format_float(-0.0f), "-0");
    EXPECT_EQ(format_float(std::numeric_limits<float>::quiet_NaN()), "NaN");
    EXPECT_EQ(format_float(std::numeric_limits<float>::infinity()), "Infinity");
    EXPECT_EQ(format_float(-std::numeric_limits<float>::infinity()), "-Infinity");
    EXPECT_EQ(format_float_json(-std::numeric_limits<float>::infinity()), "\"-Infinity\"");
    EXPECT_EQ(format_float_json(0.25f), "0.25");
}

TEST(FloatFormat, EveryPrintedFloatReadsBackToTheSameBits) {
    for (std::uint32_t pattern = 1; pattern < 0x7f800000u; pattern += 0x00012345u) {
        float value = std::bit_cast<float>(pattern);
        std::string text = format_float(value);
        float parsed = 0;
        std::from_chars(text.data(), text.data() + text.size(), parsed);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(parsed), pattern) << text;
    }
}

// ---- building the result ----

TEST(SampleReport, CollectsVariablesMatricesElementsAndPolls) {
    SampleReport report = sample_armature(lid_armature(), "lid.json", full_request({"open"}));
    ASSERT_EQ(report.clips.size(), 1u);
    const ClipSample& clip = report.clips[0];
    ASSERT_EQ(clip.samples.size(), 2u);
    const JointSample& lid = clip.samples[1].joints.at(0);
    ASSERT_EQ(lid.variables.size(), 1u);
    EXPECT_EQ(lid.variables[0].variable, Variable::offset_y);
    EXPECT_EQ(lid.variables[0].value, 0.25f);
    ASSERT_TRUE(lid.matrix.has_value());
    EXPECT_TRUE(std::signbit((*clip.samples[0].joints[0].matrix)[3]));
    EXPECT_FALSE(clip.samples[0].elements.at(0).matrix.has_value());
    ASSERT_EQ(clip.polls.size(), 1u);
    ASSERT_EQ(clip.polls[0].fired.size(), 1u);
    EXPECT_EQ(clip.polls[0].fired[0].offset, 0.6f - 0.5f);
}

TEST(SampleReport, EveryClipInFileOrderAndJointFilter) {
    SampleRequest request;
    request.times = {0.5f};
    request.joints = {"nobody"};
    SampleReport report = sample_armature(lid_armature(), "lid.json", request);
    ASSERT_EQ(report.clips.size(), 2u);
    EXPECT_EQ(report.clips[0].name, "open");
    EXPECT_EQ(report.clips[1].name, "bad");
    EXPECT_TRUE(report.clips[0].samples.at(0).joints.empty());
}

TEST(SampleReport, UnknownClipIsAnError) {
    SampleRequest request;
    request.clips = {"closed"};
    SampleReport report = sample_armature(lid_armature(), "lid.json", request);
    ASSERT_TRUE(report.clips.at(0).error.has_value());
    EXPECT_EQ(report.clips[0].error->kind, EvalErrorKind::unknown_clip);
}

// ---- JSON ----

TEST(SampleJson, GoldenOpenClip) {
    SampleReport report = sample_armature(lid_armature(), "lid.json", full_request({"open"}));
    EXPECT_EQ(render_sample_json(report),
              "{\"file\":\"lid.json\",\"clips\":[{\"name\":\"open\",\"loop\":false,\"samples\":["
              "{\"t\":0,\"joints\":[{\"joint\":\"lid\",\"variables\":{\"offset_y\":0},"
              "\"matrix\":[1,0,0,-0,0,1,0,-0,0,0,1,-0,0,0,0,1]}],"
              "\"elements\":[{\"index\":0,\"matrix\":null}]},"
              "{\"t\":0.25,\"joints\":[{\"joint\":\"lid\",\"variables\":{\"offset_y\":0.25},"
              "\"matrix\":[1,0,0,0,0,1,0,0.25,0,0,1,0,0,0,0,1]}],"
              "\"elements\":[{\"index\":0,\"matrix\":[1,0,0,0,0,1,0,0.25,0,0,1,0,0,0,0,1]}]}],"
              "\"events\":[{\"from\":0.4,\"to\":0.6,\"fired\":[{\"text\":\"!sound\","
              "\"offset\":0.100000024}]}]}]}\n");
}

TEST(SampleJson, GoldenErrorsAndOptionalKeys) {
    SampleRequest request;
    request.clips = {"bad", "closed"};
    request.times = {0};
    request.with_elements = true;
    SampleReport report = sample_armature(lid_armature(), "dir/\"lid\".json", request);
    EXPECT_EQ(render_sample_json(report),
              "{\"file\":\"dir/\\\"lid\\\".json\",\"clips\":[{\"name\":\"bad\",\"loop\":false,"
              "\"samples\":[{\"t\":0,\"joints\":[{\"joint\":\"lid\",\"variables\":{},"
              "\"error\":{\"kind\":\"sample_out_of_bounds\",\"message\":\"" +
                  kBadMessage +
                  "\"}}],\"elements\":[{\"index\":0,\"matrix\":null,\"error\":{\"kind\":"
                  "\"sample_out_of_bounds\",\"message\":\"" +
                  kBadMessage.substr(0, 39) + ", element 0" + kBadMessage.substr(39) +
                  "\"}}]}]},{\"name\":\"closed\",\"loop\":false,\"samples\":[],\"error\":{"
                  "\"kind\":\"unknown_clip\",\"message\":\"clip 'closed': the armature has no "
                  "such clip (Forge logs an error and uses the identity clip)\"}}]}\n");
}

TEST(SampleJson, NonFiniteNumbersAreStringsAndTextIsEscaped) {
    Armature armature;
    Track inf_track{
        Variable::offset_x, Interpolation::nearest, {-std::numeric_limits<float>::infinity()}};
    armature.clips = {Clip{"c\t1", true, {JointClip{"j\n", {inf_track}}}, {}}};
    SampleRequest request;
    request.times = {std::numeric_limits<float>::quiet_NaN()};
    EXPECT_EQ(render_sample_json(sample_armature(armature, "a\\b", request)),
              "{\"file\":\"a\\\\b\",\"clips\":[{\"name\":\"c\\t1\",\"loop\":true,\"samples\":["
              "{\"t\":\"NaN\",\"joints\":[{\"joint\":\"j\\n\",\"variables\":{\"offset_x\":"
              "\"-Infinity\"}}]}]}]}\n");
}

// ---- CSV ----

TEST(SampleCsv, GoldenLongFormat) {
    Armature armature = lid_armature();
    armature.clips[0].events[0].text = "say \"hi\", go";
    SampleRequest request = full_request({"open"});
    request.times = {0.25f};
    request.with_elements = false;
    request.poll_windows.push_back({0.6f, 0.7f});
    EXPECT_EQ(render_sample_csv(sample_armature(armature, "lid.json", request)),
              "clip,t,joint,variable,value\n"
              "open,0.25,lid,offset_y,0.25\n"
              "open,0.25,lid,m00,1\n"
              "open,0.25,lid,m01,0\n"
              "open,0.25,lid,m02,0\n"
              "open,0.25,lid,m03,0\n"
              "open,0.25,lid,m10,0\n"
              "open,0.25,lid,m11,1\n"
              "open,0.25,lid,m12,0\n"
              "open,0.25,lid,m13,0.25\n"
              "open,0.25,lid,m20,0\n"
              "open,0.25,lid,m21,0\n"
              "open,0.25,lid,m22,1\n"
              "open,0.25,lid,m23,0\n"
              "open,0.25,lid,m30,0\n"
              "open,0.25,lid,m31,0\n"
              "open,0.25,lid,m32,0\n"
              "open,0.25,lid,m33,1\n"
              "open,0.6,poll[0.4:0.6],fired,1\n"
              "open,0.6,event[0.4:0.6],\"say \"\"hi\"\", go\",0.100000024\n"
              "open,0.7,poll[0.6:0.7],fired,0\n");
}

TEST(SampleCsv, GoldenElementsAndErrors) {
    SampleRequest request;
    request.clips = {"open", "bad"};
    request.times = {0};
    request.with_elements = true;
    EXPECT_EQ(render_sample_csv(sample_armature(lid_armature(), "lid.json", request)),
              "clip,t,joint,variable,value\n"
              "open,0,lid,offset_y,0\n"
              "open,0,element[0],untransformed,\n"
              "bad,0,lid,error,\"" +
                  kBadMessage + "\"\n" + "bad,0,element[0],error,\"" + kBadMessage.substr(0, 39) +
                  ", element 0" + kBadMessage.substr(39) + "\"\n");
}

// ---- table ----

TEST(SampleTable, GoldenOpenClip) {
    SampleReport report = sample_armature(lid_armature(), "lid.json", full_request({"open"}));
    EXPECT_EQ(render_sample_table(report),
              "file: lid.json\n"
              "\n"
              "clip 'open' (non-looping)\n"
              "   t  lid.offset_y\n"
              "   0             0\n"
              "0.25          0.25\n"
              "\n"
              "matrices\n"
              "   t  joint  row  c0  c1  c2    c3\n"
              "   0  lid    0     1   0   0    -0\n"
              "             1     0   1   0    -0\n"
              "             2     0   0   1    -0\n"
              "             3     0   0   0     1\n"
              "0.25  lid    0     1   0   0     0\n"
              "             1     0   1   0  0.25\n"
              "             2     0   0   1     0\n"
              "             3     0   0   0     1\n"
              "\n"
              "elements\n"
              "   t  element  row            c0  c1  c2    c3\n"
              "   0  0        untransformed\n"
              "0.25  0        0               1   0   0     0\n"
              "               1               0   1   0  0.25\n"
              "               2               0   0   1     0\n"
              "               3               0   0   0     1\n"
              "\n"
              "events\n"
              "from   to  event        offset\n"
              " 0.4  0.6  !sound  0.100000024\n");
}

TEST(SampleTable, GoldenErrorsAreListedOnce) {
    SampleRequest request;
    request.clips = {"bad", "closed"};
    request.times = {0, 0.5f};
    request.poll_windows = {{0.1f, 0.2f}};
    EXPECT_EQ(render_sample_table(sample_armature(lid_armature(), "lid.json", request)),
              "file: lid.json\n"
              "\n"
              "clip 'bad' (non-looping)\n"
              "  t    lid\n"
              "  0  error\n"
              "0.5  error\n"
              "\n"
              "events\n"
              "from   to  event   offset\n"
              " 0.1  0.2  (none)\n"
              "\n"
              "errors\n"
              "  t=0, t=0.5: " +
                  kBadMessage +
                  "\n"
                  "\n"
                  "clip 'closed' (non-looping)\n"
                  "error: clip 'closed': the armature has no such clip (Forge logs an error and "
                  "uses the identity clip)\n");
}

TEST(SampleTable, WideClipsAreSplitToFitOneHundredColumns) {
    Armature armature;
    Clip clip{"wide", true, {}, {}};
    for (int j = 0; j < 6; ++j) {
        JointClip joint{"joint_number_" + std::to_string(j), {}};
        for (Variable v : {Variable::offset_x, Variable::offset_y, Variable::offset_z}) {
            joint.tracks.push_back(Track{v, Interpolation::nearest, {0.123456789f}});
        }
        clip.joint_clips.push_back(joint);
    }
    armature.clips = {clip};
    SampleRequest request;
    request.times = {0.5f};
    std::string table = render_sample_table(sample_armature(armature, "w.json", request));
    std::size_t start = 0;
    int header_lines = 0;
    while (start < table.size()) {
        std::size_t end = table.find('\n', start);
        std::string line = table.substr(start, end - start);
        EXPECT_LE(line.size(), 100u) << line;
        if (line.rfind("  t  ", 0) == 0 || line.rfind("t  ", 0) == 0) ++header_lines;
        start = end + 1;
    }
    EXPECT_GT(header_lines, 1);  // split into several tables, each repeating the t column
    EXPECT_NE(table.find("joint_number_5.offset_z"), std::string::npos);
}

TEST(SampleFormat, DispatchesOnTheFormat) {
    SampleReport report = sample_armature(lid_armature(), "lid.json", full_request({"open"}));
    EXPECT_EQ(render_sample(report, SampleFormat::json), render_sample_json(report));
    EXPECT_EQ(render_sample(report, SampleFormat::csv), render_sample_csv(report));
    EXPECT_EQ(render_sample(report, SampleFormat::table), render_sample_table(report));
}

}  // namespace
}  // namespace armlint
