// `armlint sample ASM` as a library: a state that plays an armature clip unchanged prints exactly
// what sampling that clip does (issue #12's "done when"), on the asmdemo sample pack. The state
// machine is built by hand here (what the ASM parser builds from asms/block/fan.json); the
// end-to-end variant through the binary is in cli_sample_asm_test.cpp.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include "armlint/state_sample_report.hpp"
#include "support/checking.hpp"
#include "support/state_machines.hpp"

namespace armlint {
namespace {

using namespace armlint::testing;

const std::string kArmature = "samples/pack/assets/asmdemo/armatures/block/fan.json";

struct Demo {
    Armature armature;
    StateMachine machine;
    CustomParameters custom;
    MachineContext context() const {
        return MachineContext{machine, custom, [this](const std::string& location) {
                                  return location == "asmdemo:block/fan" ? &armature : nullptr;
                              }};
    }
};

Demo demo(ClipNode spinning) {
    CheckOptions options;
    options.build_armature = true;
    Checked checked = testing::check_file(kArmature, options);
    EXPECT_TRUE(checked.check.armature) << checked.describe();
    Demo d;
    if (checked.check.armature) d.armature = *checked.check.armature;
    d.machine.parameters = {{"cycle_length", number(1)}};
    d.machine.clips = {{"spinning", std::move(spinning)}};
    d.machine.states = {"spinning"};
    d.machine.start_state = "spinning";
    return d;
}

StateSampleRequest request() {
    StateSampleRequest r;
    r.state = "spinning";
    r.times = {0.0f, 0.125f, 0.5f, 0.875f, 1.25f};
    r.poll_windows = {{0.0f, 0.75f}, {0.75f, 0.25f}};
    r.armature.with_matrix = true;
    return r;
}

std::string direct_sample(const Demo& d, const StateSampleRequest& r) {
    SampleRequest direct = r.armature;
    direct.clips = {"spin"};
    direct.times = r.times;
    direct.poll_windows = r.poll_windows;
    return render_sample(sample_armature(d.armature, kArmature, direct), SampleFormat::table);
}

std::string through_the_state(const Demo& d, const StateSampleRequest& r) {
    StateSampleReport report = sample_state(d.context(), "fan-asm.json", r);
    EXPECT_EQ(report.reference, "asmdemo:block/fan@spin");
    EXPECT_FALSE(report.model_missing);
    EXPECT_TRUE(report.armature);
    if (report.armature) report.armature->file = kArmature;
    return render_state_sample(report, SampleFormat::table);
}

TEST(StateSample, ApplyOverCycleLengthOnePrintsTheClipsOwnSample) {
    const Demo d = demo(apply(model_clip("asmdemo:block/fan", "spin"),
                              operators("/", {parameter("cycle_length")})));
    const std::string direct = direct_sample(d, request());
    const std::string state = through_the_state(d, request());
    EXPECT_NE(state.find(direct), std::string::npos) << "direct:\n"
                                                     << direct << "\nstate:\n"
                                                     << state;
}

TEST(StateSample, ABareModelClipPrintsTheClipsOwnSample) {
    const Demo d = demo(model_clip("asmdemo:block/fan", "spin"));
    const std::string direct = direct_sample(d, request());
    const std::string state = through_the_state(d, request());
    EXPECT_NE(state.find(direct), std::string::npos) << "direct:\n"
                                                     << direct << "\nstate:\n"
                                                     << state;
}

TEST(StateSample, TheClipTimesAreTheTreesTimes) {
    Demo d = demo(apply(model_clip("asmdemo:block/fan", "spin"),
                        operators("/", {parameter("cycle_length")})));
    d.custom["unused"] = 1;
    d.machine.parameters = {{"cycle_length", number(4)}};
    const StateSampleReport report = sample_state(d.context(), "fan-asm.json", request());
    ASSERT_EQ(report.times.size(), 5u);
    EXPECT_EQ(*report.times[2].clip_time, 0.125f);  // 0.5 / 4
    ASSERT_TRUE(report.armature);
    EXPECT_EQ(report.armature->clips.at(0).samples.at(2).t, 0.125f);
    EXPECT_EQ(report.armature->clips.at(0).polls.at(0).window.to, 0.1875f);  // 0.75 / 4
}

TEST(StateSample, JsonAndCsvCarryTheStateAndTheArmatureClip) {
    Demo d = demo(trigger_positive(
        apply(model_clip("asmdemo:block/fan", "spin"), operators("/", {parameter("cycle_length")})),
        operators("-", {number(0.5f)}), "!transition:spinning"));
    d.machine.transitions = {{"spinning", "spinning"}};
    const StateSampleReport report = sample_state(d.context(), "fan-asm.json", request());
    rapidjson::Document json;
    json.Parse(render_state_sample(report, SampleFormat::json).c_str());
    ASSERT_FALSE(json.HasParseError());
    EXPECT_STREQ(json["state"].GetString(), "spinning");
    EXPECT_STREQ(json["plays"].GetString(), "asmdemo:block/fan@spin");
    EXPECT_EQ(json["times"].Size(), 5u);
    EXPECT_STREQ(json["armature"]["clips"][0]["name"].GetString(), "spin");
    const auto& fired = json["events"][0]["fired"];
    ASSERT_GE(fired.Size(), 1u);
    EXPECT_STREQ(fired[0]["text"].GetString(), "!transition:spinning");
    EXPECT_STREQ(fired[0]["effect"].GetString(), "transition");
    EXPECT_STREQ(fired[0]["target"].GetString(), "spinning");
    const std::string csv = render_state_sample(report, SampleFormat::csv);
    EXPECT_EQ(csv.rfind("clip,t,joint,variable,value\nstate:spinning,0,,clip_time,0\n", 0), 0u)
        << csv;
    EXPECT_NE(csv.find("\nstate:spinning,0.75,effect[0:0.75],!transition:spinning,transition to "
                       "spinning\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("\nspin,0.5,blades,angle,180\n"), std::string::npos) << csv;
}

TEST(StateSample, ErrorsAndMissingModelsAreReported) {
    Demo d = demo(apply(model_clip("asmdemo:block/nope", "spin"), parameter("missing")));
    StateSampleReport report = sample_state(d.context(), "fan-asm.json", request());
    std::vector<std::string> errors, not_evaluated;
    collect_state_errors(report, errors, not_evaluated);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("Couldn't resolve parameter value missing"), std::string::npos);
    d.custom["missing"] = 0.5f;
    report = sample_state(d.context(), "fan-asm.json", request());
    EXPECT_TRUE(report.model_missing);
    EXPECT_FALSE(report.armature);
    EXPECT_NE(render_state_sample(report, SampleFormat::table).find("which Forge does not find"),
              std::string::npos);
    d.machine.clips[0].second =
        slerp(identity_clip(), identity_clip(), identity_value(), number(1));
    report = sample_state(d.context(), "fan-asm.json", request());
    errors.clear();
    collect_state_errors(report, errors, not_evaluated);
    EXPECT_TRUE(errors.empty());
    EXPECT_TRUE(not_evaluated.empty());
    EXPECT_TRUE(report.blend);
}

}  // namespace
}  // namespace armlint
