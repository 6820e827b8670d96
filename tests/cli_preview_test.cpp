// End-to-end tests of `armlint preview` through the real binary.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cmath>
#include <regex>

#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_pack.hpp"

namespace armlint {
namespace {

using testing::count_of;
using testing::run_armlint;

const std::string kPress = "samples/pack/assets/armlint_demo/armatures/block/press.json";

std::string element_group(const std::string& svg, int index) {
    const std::string open = "<g data-element=\"" + std::to_string(index) + "\"";
    const std::size_t at = svg.find(open);
    if (at == std::string::npos) return "";
    // Element groups hold no nested <g data-element>; they end before the next one.
    const std::size_t end = svg.find("<g data-element=", at + open.size());
    return svg.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// The vertices of a face's outline, in vanilla's vertex order.
std::vector<std::array<double, 2>> face_points(const std::string& group, const std::string& face) {
    const std::size_t at = group.find("data-face=\"" + face + "\"");
    if (at == std::string::npos) return {};
    const std::size_t d = group.find(" d=\"", at);
    const std::string path = group.substr(d + 4, group.find('"', d + 4) - d - 4);
    std::vector<std::array<double, 2>> points;
    const std::regex point(R"([ML](-?[0-9.]+) (-?[0-9.]+))");
    for (auto it = std::sregex_iterator(path.begin(), path.end(), point);
         it != std::sregex_iterator(); ++it) {
        points.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
    }
    return points;
}

double attribute_number(const std::string& svg, const std::string& name, int which = 0) {
    const std::size_t at = svg.find(name + "=\"");
    std::istringstream in(svg.substr(at + name.size() + 2));
    double value = 0;
    for (int i = 0; i <= which; ++i)
        in >> value;
    return value;
}

TEST(PreviewCli, SvgFrameHasEveryElementAndItsTime) {
    const auto run = run_armlint({"preview", kPress, "--clip", "work", "--at", "0.25"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find(R"(data-t="0.25" data-clip="work" data-view="iso")"), std::string::npos);
    for (int i = 0; i < 4; ++i)
        EXPECT_EQ(count_of(run.out, "<g data-element=\"" + std::to_string(i) + "\""), 1u) << i;
    EXPECT_EQ(count_of(run.out, "<g data-element="), 4u);
    EXPECT_NE(run.out.find(R"(<g data-element="2" data-joint="piston" data-moved="true")"),
              std::string::npos);
    EXPECT_NE(run.out.find(R"(<g data-element="0" data-joint="" data-moved="false")"),
              std::string::npos);
    // The pack's four textures are embedded; faces map them with an affine transform.
    EXPECT_EQ(count_of(run.out, "href=\"data:image/png;base64,iVBORw0KGgo"), 4u);
    EXPECT_NE(run.out.find("<use href=\"#armlint-tex-"), std::string::npos);
    EXPECT_NE(run.err.find("parent `block/block` is outside the pack"), std::string::npos)
        << run.err;
}

// The piston moves by offset_x = -0.1875 at t = 0.25 (sample 1 of [0, -0.1875, -0.1875, 0]):
// from the north, -x is to the right, 0.1875 blocks; the body does not move.
TEST(PreviewCli, ElementsMoveByTheEvaluatorsTranslation) {
    const auto rest =
        run_armlint({"preview", kPress, "--clip", "work", "--at", "0", "--view", "front"});
    const auto out =
        run_armlint({"preview", kPress, "--clip", "work", "--at", "0.25", "--view", "front"});
    ASSERT_EQ(out.exit_code, 0) << out.err;
    const double scale = attribute_number(out.out, "data-scale");
    EXPECT_EQ(scale, attribute_number(rest.out, "data-scale"));
    const auto before = face_points(element_group(rest.out, 2), "north");
    const auto after = face_points(element_group(out.out, 2), "north");
    ASSERT_EQ(before.size(), 4u);
    ASSERT_EQ(after.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(after[i][0] - before[i][0], 0.1875 * scale, 0.02) << i;
        EXPECT_NEAR(after[i][1], before[i][1], 0.011) << i;
    }
    EXPECT_EQ(face_points(element_group(rest.out, 0), "north"),
              face_points(element_group(out.out, 0), "north"));
}

// The lid's corners at t = 0.75 of `open` are the evaluator's matrix (as `sample --elements`
// prints it) applied to the model's corners, projected from the north.
TEST(PreviewCli, RotatedLidMatchesSampleElements) {
    const auto sample = run_armlint(
        {"sample", kPress, "--clip", "open", "--at", "0.75", "--elements", "--format", "json"});
    ASSERT_EQ(sample.exit_code, 0) << sample.err;
    rapidjson::Document doc;
    ASSERT_FALSE(doc.Parse(sample.out.c_str()).HasParseError());
    const auto& lid = doc["clips"][0]["samples"][0]["elements"][0];  // the lowest index held
    ASSERT_EQ(lid["index"].GetInt(), 1);
    ASSERT_TRUE(lid["matrix"].IsArray());
    const auto m = [&](int r, int c) { return lid["matrix"][r * 4 + c].GetDouble(); };
    const auto run = run_armlint({"preview", kPress, "--clip", "open", "--at", "0.75", "--view",
                                  "front", "--format", "svg"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const double scale = attribute_number(run.out, "data-scale");
    const double cx = attribute_number(run.out, "data-centre", 0);
    const double cy = attribute_number(run.out, "data-centre", 1);
    const auto points = face_points(element_group(run.out, 1), "north");
    ASSERT_EQ(points.size(), 4u);
    // The lid is from (1, 9, 1) to (15, 12, 15); the north face's vertices are (east, up),
    // (east, down), (west, down), (west, up) at z = 1.
    const std::array<std::array<double, 3>, 4> corners = {
        {{15, 12, 1}, {15, 9, 1}, {1, 9, 1}, {1, 12, 1}}};
    for (std::size_t i = 0; i < 4; ++i) {
        const double x = corners[i][0] / 16, y = corners[i][1] / 16, z = corners[i][2] / 16;
        const double mx = m(0, 0) * x + m(0, 1) * y + m(0, 2) * z + m(0, 3);
        const double my = m(1, 0) * x + m(1, 1) * y + m(1, 2) * z + m(1, 3);
        EXPECT_NEAR(points[i][0], cx - (mx - 0.5) * scale, 0.011) << i;  // right is -x
        EXPECT_NEAR(points[i][1], cy - (my - 0.5) * scale, 0.011) << i;
    }
    // 70 degrees open: the lid's lower north edge has risen far above where it was (y = 9/16).
    EXPECT_LT(points[1][1], cy - (9.0 / 16 - 0.5) * scale - 0.5 * scale);
}

TEST(PreviewCli, HighlightMovingGreysWhatTheClipNeverMoves) {
    const auto run = run_armlint({"preview", kPress, "--clip", "work", "--highlight-moving"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(element_group(run.out, 0).find(R"(class="greyed")"), std::string::npos);
    EXPECT_NE(element_group(run.out, 1).find(R"(class="greyed")"), std::string::npos);
    EXPECT_EQ(element_group(run.out, 2).find(R"(class="greyed")"), std::string::npos);
    EXPECT_EQ(element_group(run.out, 3).find(R"(class="greyed")"), std::string::npos);
}

// Each clip of the page greys what that clip never moves: open moves only the lid.
TEST(PreviewCli, HtmlGreysPerClip) {
    const testing::TempPack dir("preview-grey");
    const std::string page = dir.path("press.html");
    const auto run =
        run_armlint({"preview", kPress, "--frames", "2", "--highlight-moving", "-o", page});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string html = testing::read_file(page);
    const auto frame = [&](int clip) {
        const std::size_t at = html.find("<template data-clip=\"" + std::to_string(clip) + "\"");
        return html.substr(at, html.find("</template>", at) - at);
    };
    EXPECT_EQ(element_group(frame(0), 1).find("greyed"), std::string::npos);  // open: the lid
    EXPECT_NE(element_group(frame(0), 2).find("greyed"), std::string::npos);
    EXPECT_NE(element_group(frame(1), 1).find("greyed"), std::string::npos);  // work: not it
    EXPECT_EQ(element_group(frame(1), 2).find("greyed"), std::string::npos);
}

// Without clips there is still the rest pose to look at.
TEST(PreviewCli, AnArmatureWithoutClipsShowsTheRestPose) {
    const testing::TempPack pack("preview-noclips");
    const std::string armature = pack.write("assets/demo/armatures/block/still.json",
                                            R"({"joints": {"j": {"0": [1]}}, "clips": {}})");
    pack.write("assets/demo/models/block/still.json", R"({"elements": [{"from": [0, 0, 0],
      "to": [16, 8, 16], "faces": {"up": {"texture": "#a"}, "north": {"texture": "#a"}}}]})");
    const auto svg = run_armlint({"preview", armature});
    ASSERT_EQ(svg.exit_code, 0) << svg.err;
    EXPECT_NE(svg.out.find(R"(data-t="0" data-clip="")"), std::string::npos);
    EXPECT_NE(svg.out.find(R"(<g data-element="0" data-joint="j" data-moved="false")"),
              std::string::npos);
    const auto html = run_armlint({"preview", armature, "--format", "html"});
    ASSERT_EQ(html.exit_code, 0) << html.err;
    EXPECT_EQ(count_of(html.out, "<template data-clip="), 1u);
    EXPECT_NE(html.out.find("(rest pose)"), std::string::npos);
    const auto plot = run_armlint({"plot", armature});
    EXPECT_EQ(plot.exit_code, 0);
    EXPECT_NE(plot.err.find("no clips"), std::string::npos);
}

TEST(PreviewCli, HtmlHasEveryFrameOfEveryClipOffline) {
    const testing::TempPack dir("preview-html");
    const std::string page = dir.path("press.html");
    const auto run = run_armlint({"preview", kPress, "--frames", "12", "-o", page});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string html = testing::read_file(page);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(count_of(html, "<template data-clip="), 24u);
    EXPECT_NE(html.find(R"(<template data-clip="1" data-frame="11" data-t="0.9166667">)"),
              std::string::npos);
    EXPECT_NE(html.find(R"(data-event="creak" data-time="0.5" style="left:54.545%")"),
              std::string::npos);
    EXPECT_NE(html.find(R"(<option value="1" data-name="work">work (loops)</option>)"),
              std::string::npos);
    EXPECT_NE(html.find("img-src data:"), std::string::npos);  // the CSP: nothing else loads
    EXPECT_EQ(count_of(html, "http:"), count_of(html, "http://www.w3.org/2000/svg"));
    EXPECT_EQ(count_of(html, "https:"), 0u);
    // Textures once for the page, not once per frame.
    EXPECT_EQ(count_of(html, "data:image/png;base64,"), 4u);
}

// A model whose elements come from its parent, a parent outside the pack, textures the pack
// does not have: flat joint colours with a legend.
TEST(PreviewCli, ParentsAreFollowedWithinThePack) {
    const testing::TempPack pack("preview-parents");
    const std::string armature = pack.write("assets/demo/armatures/block/fan.json", R"({
  "joints": {"blade": {"1": [1]}, "far": {"9": [1]}},
  "clips": {"spin": {"loop": true, "joint_clips": {"blade": [
    {"variable": "axis_y", "type": "uniform", "interpolation": "nearest", "samples": [1]},
    {"variable": "angle", "type": "uniform", "interpolation": "linear", "samples": [0, 120, 240]}]},
    "events": {}}}
})");
    pack.write("assets/demo/models/block/fan.json", R"({"parent": "demo:block/fan_base",
      "elements": [], "textures": {"all": "demo:block/none"}})");
    pack.write("assets/demo/models/block/fan_base.json", R"({"parent": "block/cube_all",
      "elements": [
        {"from": [0, 0, 0], "to": [16, 2, 16], "faces": {"up": {"texture": "#all"}}},
        {"from": [2, 2, 7], "to": [14, 3, 9], "faces": {"up": {"texture": "#all"},
          "north": {"texture": "#missing"}}}]})");
    const auto run = run_armlint({"preview", armature, "--at", "0.25"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.err.find("elements from the parent"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("`block/cube_all` is outside the pack"), std::string::npos);
    EXPECT_NE(
        run.err.find("textures not in the pack, drawn in flat joint colours: demo:block/none"),
        std::string::npos);
    EXPECT_NE(run.err.find("never defines"), std::string::npos);
    EXPECT_NE(run.err.find("joint `far` names element 9, but the model has 2 elements"),
              std::string::npos);
    EXPECT_NE(run.out.find(R"(<g data-element="1" data-joint="blade" data-moved="true")"),
              std::string::npos);
    EXPECT_EQ(run.out.find("data:image"), std::string::npos);
    EXPECT_NE(run.out.find(">blade</text>"), std::string::npos);  // the legend
    EXPECT_NE(run.out.find(">no joint</text>"), std::string::npos);
}

TEST(PreviewCli, TheModelMustBeFound) {
    const testing::TempPack pack("preview-missing");
    const std::string armature = pack.write("assets/demo/armatures/block/x.json",
                                            testing::read_file("samples/good/fan.json"));
    const auto missing = run_armlint({"preview", armature});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("cannot read " + pack.path("assets/demo/models/block/x.json")),
              std::string::npos)
        << missing.err;
    const auto outside = run_armlint({"preview", "samples/good/fan.json"});
    EXPECT_EQ(outside.exit_code, 2);
    EXPECT_NE(outside.err.find("give it with --model"), std::string::npos) << outside.err;
    const std::string model = pack.write("m.json", R"({"elements": [{"from": [0, 0, 0],
      "to": [16, 16, 16], "faces": {"up": {"texture": "#a"}}}]})");
    const auto given = run_armlint({"preview", "samples/good/fan.json", "--model", model});
    EXPECT_EQ(given.exit_code, 0) << given.err;
    EXPECT_NE(given.out.find("<g data-element=\"0\""), std::string::npos);
    const std::string broken = pack.write("broken.json", "{\"elements\": [");
    EXPECT_EQ(run_armlint({"preview", "samples/good/fan.json", "--model", broken}).exit_code, 2);
}

TEST(PreviewCli, BadInputIsAUsageErrorOrRefused) {
    EXPECT_EQ(run_armlint({"preview", kPress, "--at", "soon"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"preview", kPress, "--clip", "shut"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"preview", kPress, "--view", "diagonal"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"preview", kPress, "--frames", "0"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"preview", kPress, "-o", "/no/such/dir/x.svg"}).exit_code, 2);
    const auto bad = run_armlint({"preview", "samples/bad/unknown-variable.json"});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_TRUE(bad.out.empty());
}

TEST(PreviewCli, EveryViewDrawsEveryElement) {
    for (const char* view : {"iso", "front", "side", "top"}) {
        const auto run = run_armlint({"preview", kPress, "--view", view, "--at", "0.5"});
        ASSERT_EQ(run.exit_code, 0) << view << run.err;
        EXPECT_NE(run.out.find(std::string("data-view=\"") + view + "\""), std::string::npos);
        EXPECT_EQ(count_of(run.out, "<g data-element="), 4u) << view;
    }
}

}  // namespace
}  // namespace armlint
