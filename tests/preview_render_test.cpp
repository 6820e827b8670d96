// The preview's pure parts besides the geometry: the model's parent chain across pack roots
// (--assets), and what a standalone frame writes around the model (compass, legend notes).
#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "render/model_resolve.hpp"
#include "render/preview_svg.hpp"
#include "support/compass.hpp"

namespace armlint::render {
namespace {

struct Files {
    std::map<std::string, std::string> bytes;
    ReadFile reader() const {
        return [this](const std::string& path) -> std::optional<std::string> {
            auto it = bytes.find(path);
            return it == bytes.end() ? std::nullopt : std::optional<std::string>(it->second);
        };
    }
};

const Files kVanillaChild{{
    {"p/assets/demo/models/block/x.json",
     R"({"parent": "block/cube_all", "textures": {"all": "demo:blocks/x"}})"},
    {"v/assets/minecraft/models/block/cube_all.json",
     R"({"parent": "block/cube", "textures": {"up": "#all"}})"},
    {"v/assets/minecraft/models/block/cube.json",
     R"({"elements": [{"from": [0, 0, 0], "to": [16, 16, 16], "faces": {"up": {"texture": "#up"}}}]})"},
}};

TEST(PreviewResolve, ParentsOutsideThePackComeFromTheOtherRoots) {
    const Files& files = kVanillaChild;
    const ModelResolution found =
        resolve_model("p/assets/demo/models/block/x.json", "p/", files.reader(), {"w/", "v/"});
    ASSERT_TRUE(found.model);
    EXPECT_EQ(found.model->elements.size(), 1u);
    EXPECT_EQ(found.model->elements_file, "v/assets/minecraft/models/block/cube.json");
    EXPECT_EQ(found.model->chain.size(), 3u);
    EXPECT_TRUE(found.model->unresolved_parent.empty());
    EXPECT_EQ(resolve_texture(*found.model, "up"), "demo:blocks/x");
}

TEST(PreviewResolve, AMissingParentLeavesTheElementsUnknown) {
    const Files& files = kVanillaChild;
    const ModelResolution alone =
        resolve_model("p/assets/demo/models/block/x.json", "p/", files.reader());
    ASSERT_TRUE(alone.model);
    EXPECT_TRUE(alone.model->elements.empty());
    EXPECT_EQ(alone.model->unresolved_parent, "block/cube_all");
    EXPECT_FALSE(alone.model->unresolved_builtin);
    ASSERT_EQ(alone.model->notes.size(), 1u);
    EXPECT_NE(alone.model->notes[0].find(
                  "(p/assets/minecraft/models/block/cube_all.json not found): its elements are "
                  "unknown here"),
              std::string::npos)
        << alone.model->notes[0];
    // Every root tried is named.
    const ModelResolution elsewhere =
        resolve_model("p/assets/demo/models/block/x.json", "p/", files.reader(), {"w/"});
    ASSERT_TRUE(elsewhere.model);
    EXPECT_NE(elsewhere.model->notes[0].find("(p/assets/minecraft/models/block/cube_all.json, "
                                             "w/assets/minecraft/models/block/cube_all.json: "
                                             "none found)"),
              std::string::npos)
        << elsewhere.model->notes[0];

    // A builtin parent is code; a missing parent after the elements were found changes nothing.
    Files more;
    more.bytes["p/assets/d/models/gen.json"] = R"({"parent": "builtin/generated"})";
    more.bytes["p/assets/d/models/own.json"] =
        R"({"parent": "block/block", "elements": [{"from": [0, 0, 0], "to": [1, 1, 1]}]})";
    const ModelResolution generated =
        resolve_model("p/assets/d/models/gen.json", "p/", more.reader());
    EXPECT_EQ(generated.model->unresolved_parent, "builtin/generated");
    EXPECT_TRUE(generated.model->unresolved_builtin);
    const ModelResolution own = resolve_model("p/assets/d/models/own.json", "p/", more.reader());
    EXPECT_TRUE(own.model->unresolved_parent.empty());
    EXPECT_NE(own.model->notes[0].find("it contributes nothing here"), std::string::npos);
}

using Label = testing::CompassLabel;

std::vector<Label> compass(const std::string& svg) {
    return testing::compass_labels(svg);
}

double svg_size(const std::string& svg, const std::string& name) {
    const std::size_t at = svg.find(name + "=\"");
    return std::stod(svg.substr(at + name.size() + 2));
}

// A floor-sized picture (nothing but the block), at any scale: every label is inside it.
TEST(PreviewFrame, CompassLettersStayInsideThePicture) {
    for (const ViewKind view : {ViewKind::iso, ViewKind::front, ViewKind::side, ViewKind::top}) {
        for (const double size : {40.0, 560.0, 4000.0}) {
            PreviewStyle style;
            style.view = view;
            style = fit_style(style, size);
            const std::string svg = render_preview_frame(style, Scene{}, {"", 0}, true);
            const double width = svg_size(svg, "width"), height = svg_size(svg, "height");
            const std::vector<Label> labels = compass(svg);
            std::string named;
            for (const Label& l : labels) {
                named += l.direction;
                EXPECT_GE(l.x, 5) << named;
                EXPECT_LE(l.x, width - 5) << named;
                EXPECT_GE(l.y - 12, 0) << named;
                EXPECT_LE(l.y, height) << named;
            }
            std::sort(named.begin(), named.end());
            EXPECT_EQ(named.substr(named.find_first_not_of(' ')), "ENSW")
                << kViewNames[static_cast<std::size_t>(view)] << " " << size;
        }
    }
}

// Legend notes are lines under the entries, broken between words to the picture's width, and
// the picture grows to hold them.
TEST(PreviewFrame, LegendNotesWrapUnderTheEntries) {
    PreviewStyle style;
    style.view = ViewKind::front;
    style = fit_style(style, 200);
    const std::string plain = render_preview_frame(style, Scene{}, {"", 0}, true);
    style.legend.push_back({"lid", "#4e79a7"});
    style.legend_notes.push_back(
        "flat colours: textures not found: minecraft:blocks/stone, minecraft:blocks/dirt, "
        "minecraft:blocks/planks_oak and 4 more");
    const std::string noted = render_preview_frame(style, Scene{}, {"", 0}, true);
    const std::regex note(R"re(<text class="note" y="([0-9.]+)">([^<]*)</text>)re");
    std::vector<std::pair<double, std::string>> lines;
    for (auto it = std::sregex_iterator(noted.begin(), noted.end(), note);
         it != std::sregex_iterator(); ++it) {
        lines.emplace_back(std::stod((*it)[1]), (*it)[2]);
    }
    ASSERT_GE(lines.size(), 2u);
    std::string joined;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        EXPECT_LE(lines[i].second.size() * 7, svg_size(noted, "width")) << lines[i].second;
        if (i > 0) {
            EXPECT_GT(lines[i].first, lines[i - 1].first);
        }
        joined += (i > 0 ? " " : "") + lines[i].second;
    }
    EXPECT_EQ(joined, style.legend_notes[0]);
    EXPECT_GE(svg_size(noted, "height"),
              svg_size(plain, "height") + 22 * static_cast<double>(lines.size() + 1) - 1);
}

}  // namespace
}  // namespace armlint::render
