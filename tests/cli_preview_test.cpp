// End-to-end tests of `armlint preview` through the real binary.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cmath>
#include <regex>

#include "support/checking.hpp"
#include "support/compass.hpp"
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

// A model whose only parent is vanilla's (Solar's phenomena: `block/cube_all`, a texture of its
// own): the elements are unknown without --assets, which the preview says instead of counting
// them as none; with the project's fake vanilla folder it draws the parent's cube.
const std::string kFakeVanilla = "tests/data/fake-vanilla";

// The legend's notes under a standalone frame, their lines joined.
std::string legend_notes(const std::string& svg) {
    std::string out;
    const std::regex line(R"re(<text class="note" y="[0-9.]+">([^<]*)</text>)re");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator();
         ++it) {
        out += (out.empty() ? "" : " ") + (*it)[1].str();
    }
    return out;
}

struct VanillaChild {
    testing::TempPack pack{"preview-vanilla"};
    std::string armature;
    explicit VanillaChild(const std::string& texture) {
        armature = pack.write("assets/demo/armatures/block/phenomena.json", R"({
  "joints": {"center": {"0": [1.0]}},
  "clips": {"shrink": {"loop": false, "joint_clips": {"center": [
    {"variable": "scale", "type": "uniform", "interpolation": "linear", "samples": [1, 0.5]}]},
    "events": {}}}
})");
        pack.write("assets/demo/models/block/phenomena.json",
                   R"({"parent": "block/cube_all", "textures": {"all": ")" + texture + R"("}})");
    }
};

TEST(PreviewCli, AParentOutsideThePackIsNamedNotCountedAsNoElements) {
    const VanillaChild child("demo:blocks/phenomena");
    const auto run = run_armlint({"preview", child.armature});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.err.find("parent `block/cube_all` is outside the pack (" +
                           child.pack.path("assets/minecraft/models/block/cube_all.json") +
                           " not found): its elements are unknown here; give the folder that "
                           "holds it with --assets DIR"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(run.err.find("0 elements"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("moves nothing"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("no elements"), std::string::npos) << run.err;
    EXPECT_EQ(count_of(run.out, "<g data-element="), 0u);
    // The picture says why it is empty.
    EXPECT_EQ(legend_notes(run.out),
              "nothing drawn: the elements are in the parent `block/cube_all`, not in the pack: "
              "give --assets DIR");
    // Given folders that lack it, the preview says so too.
    const testing::TempPack empty("preview-empty-assets");
    empty.write("assets/minecraft/models/block/other.json", "{}");
    const auto lacking = run_armlint({"preview", child.armature, "--assets", empty.path("assets")});
    ASSERT_EQ(lacking.exit_code, 0) << lacking.err;
    EXPECT_NE(lacking.err.find(empty.path("assets/minecraft/models/block/cube_all.json") +
                               ": none found"),
              std::string::npos)
        << lacking.err;
    EXPECT_NE(legend_notes(lacking.out).find("which no --assets folder has"), std::string::npos);
    EXPECT_EQ(lacking.err.find("moves nothing"), std::string::npos) << lacking.err;
}

TEST(PreviewCli, AssetsFoldersGiveTheParentsElements) {
    const VanillaChild child("demo:blocks/phenomena");
    // The folder that holds assets/, the assets/ folder itself, with or without a slash.
    for (const std::string& dir :
         {kFakeVanilla, kFakeVanilla + "/", kFakeVanilla + "/assets", kFakeVanilla + "/assets/"}) {
        const auto run = run_armlint({"preview", child.armature, "--assets", dir});
        ASSERT_EQ(run.exit_code, 0) << dir << run.err;
        EXPECT_NE(run.err.find("elements from the parent " + kFakeVanilla +
                               "/assets/minecraft/models/block/cube.json"),
                  std::string::npos)
            << dir << run.err;
        EXPECT_EQ(run.err.find("outside the pack"), std::string::npos) << dir << run.err;
        EXPECT_EQ(count_of(run.out, "<g data-element="), 1u) << dir;
        const std::string cube = element_group(run.out, 0);
        EXPECT_NE(cube.find(R"(data-joint="center")"), std::string::npos) << dir;
        EXPECT_EQ(count_of(cube, "data-face="), 3u) << dir;  // iso: up, north, west
        // Its texture is in neither place: flat, and the legend says so.
        EXPECT_NE(run.out.find(">center</text>"), std::string::npos) << dir;
        EXPECT_EQ(legend_notes(run.out), "flat colours: textures not found: demo:blocks/phenomena")
            << dir;
    }
    // The HTML page's legend says it too.
    const auto html = run_armlint(
        {"preview", child.armature, "--assets", kFakeVanilla, "--format", "html", "--frames", "2"});
    ASSERT_EQ(html.exit_code, 0) << html.err;
    EXPECT_NE(
        html.out.find(
            R"(<li class="note">flat colours: textures not found: demo:blocks/phenomena</li>)"),
        std::string::npos);
    EXPECT_EQ(run_armlint({"preview", child.armature, "--assets", "no/such/folder"}).exit_code, 2);
    // --help (and so the man page and the completion, made from the same options) lists it.
    const auto help = run_armlint({"preview", "--help"});
    EXPECT_NE(help.out.find("--assets DIR"), std::string::npos) << help.out;
}

// Textures are looked up in the --assets folders too; a vanilla texture that is in none of them
// is drawn flat, and the legend says which and where to find it.
TEST(PreviewCli, VanillaTexturesComeFromTheAssetsFolders) {
    const VanillaChild found("blocks/test_checker");
    const auto textured = run_armlint({"preview", found.armature, "--assets", kFakeVanilla});
    ASSERT_EQ(textured.exit_code, 0) << textured.err;
    EXPECT_EQ(count_of(textured.out, "href=\"data:image/png;base64,iVBORw0KGgo"), 1u);
    EXPECT_EQ(count_of(element_group(textured.out, 0), "<use href=\"#armlint-tex-0\""), 3u);
    EXPECT_EQ(legend_notes(textured.out), "");
    EXPECT_EQ(textured.out.find(">center</text>"), std::string::npos);  // no flat face

    const VanillaChild stone("blocks/stone");
    const auto flat = run_armlint({"preview", stone.armature, "--assets", kFakeVanilla});
    ASSERT_EQ(flat.exit_code, 0) << flat.err;
    EXPECT_NE(flat.err.find("textures not in the pack or the --assets folders, drawn in flat "
                            "joint colours: minecraft:blocks/stone"),
              std::string::npos)
        << flat.err;
    EXPECT_EQ(legend_notes(flat.out), "flat colours: textures not found: minecraft:blocks/stone");
    EXPECT_EQ(flat.out.find("data:image"), std::string::npos);

    // Without --assets, a vanilla texture of a model with its own elements says where to look.
    const testing::TempPack pack("preview-vanilla-texture");
    const std::string armature = pack.write("assets/demo/armatures/block/slab.json",
                                            R"({"joints": {"j": {"0": [1]}}, "clips": {}})");
    pack.write("assets/demo/models/block/slab.json", R"({"textures": {"a": "blocks/stone"},
      "elements": [{"from": [0, 0, 0], "to": [16, 8, 16], "faces": {"up": {"texture": "#a"}}}]})");
    const auto hint = run_armlint({"preview", armature});
    ASSERT_EQ(hint.exit_code, 0) << hint.err;
    EXPECT_EQ(legend_notes(hint.out),
              "flat colours: textures not found: minecraft:blocks/stone (vanilla textures: give "
              "--assets DIR)");
}

using testing::compass_labels;
using Compass = testing::CompassLabel;

// Every view names all four directions, inside the picture and above the legend: across the
// screen beside the floor's edges, and for front and side where the camera is and looks.
TEST(PreviewCli, EveryViewNamesTheFourDirections) {
    for (const char* view : {"iso", "front", "side", "top"}) {
        const auto run = run_armlint({"preview", kPress, "--view", view});
        ASSERT_EQ(run.exit_code, 0) << view << run.err;
        const double width = attribute_number(run.out, "width");
        std::smatch legend;
        ASSERT_TRUE(std::regex_search(
            run.out, legend,
            std::regex(R"re(<g class="legend" transform="translate\(24 ([0-9.]+)\)")re")));
        const double caption = std::stod(legend[1]);  // the caption's baseline
        const std::vector<Compass> labels = compass_labels(run.out);
        std::string named;
        for (const Compass& c : labels) {
            named += c.direction + " ";
            EXPECT_GE(c.x, 6) << view << " " << c.direction;
            EXPECT_LE(c.x, width - 6) << view << " " << c.direction;
            EXPECT_GE(c.y, 12) << view << " " << c.direction;  // 12px text, baseline y
            EXPECT_LT(c.y + 4, caption - 10) << view << " " << c.direction;  // the caption's top
        }
        for (const char* d : {"N", "E", "S", "W"})
            EXPECT_NE(named.find(d), std::string::npos) << view << ": " << named;
        const auto at = [&](const std::string& d) {
            for (const Compass& c : labels)
                if (c.direction == d) return c;
            return Compass{};
        };
        const std::string v = view;
        if (v == "top") {
            EXPECT_LT(at("N").y, at("S").y);
            EXPECT_LT(at("W").x, at("E").x);
        } else if (v == "front") {  // from the north: east is on the left
            EXPECT_LT(at("E").x, at("W").x);
            EXPECT_NE(run.out.find(">seen from the N, looking S</text>"), std::string::npos);
        } else if (v == "side") {  // from the east: south is on the left
            EXPECT_LT(at("S").x, at("N").x);
            EXPECT_NE(run.out.find(">seen from the E, looking W</text>"), std::string::npos);
        } else {  // iso, from the north-west: the near edges N and W are lower, N on the left
            EXPECT_GT(at("N").y, at("S").y);
            EXPECT_GT(at("W").y, at("E").y);
            EXPECT_LT(at("N").x, at("W").x);
            EXPECT_LT(at("E").x, at("S").x);
        }
    }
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
    // A model that cannot be read is refused where the checker's diagnostic points, in its words.
    const std::string broken = pack.write("broken.json", "{\"elements\": [");
    const auto refused = run_armlint({"preview", "samples/good/fan.json", "--model", broken});
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(
        refused.err.find(broken + ":1:15: the file ends inside the elements list: its `[` is never "
                                  "closed"),
        std::string::npos)
        << refused.err;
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
