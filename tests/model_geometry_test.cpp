// A model's geometry as the model kind's walker reads it for pictures (build_model_geometry):
// boxes, rotations, faces and textures with Minecraft's number rules, keys written twice, values
// of the wrong kind; and that reading it adds nothing to what `check` says of a model.
#include <gtest/gtest.h>

#include <cmath>

#include "armlint/check.hpp"
#include "render/model_resolve.hpp"

namespace armlint {
namespace {

struct Read {
    std::optional<ModelGeometry> geometry;
    std::vector<Diagnostic> diagnostics;
    ModelFacts facts;
};

Read read(const std::string& text, bool geometry = true) {
    MemorySource source("m.json", text);
    CheckOptions options;
    options.build_model_geometry = geometry;
    FileCheck check = check_file(source, FileKind::block_model, options);
    Tally tally;
    return {std::move(check.model_geometry), take_in_file_order(check.sink, tally),
            check.facts.model()};
}

ModelGeometry geometry_of(const std::string& text) {
    Read r = read(text);
    EXPECT_TRUE(r.geometry) << text;
    return r.geometry ? std::move(*r.geometry) : ModelGeometry{};
}

std::array<float, 3> vec(float x, float y, float z) {
    return {x, y, z};
}

// An element's box and its own rotation (which it must have).
struct Box {
    std::string name;
    std::array<float, 3> from, to;
    bool shade;
    ElementRotation rotation;
};

void expect_box(const ModelElement& e, const Box& want) {
    EXPECT_EQ(e.name, want.name);
    EXPECT_EQ(e.from, want.from);
    EXPECT_EQ(e.to, want.to);
    EXPECT_EQ(e.shade, want.shade);
    ASSERT_TRUE(e.rotation);
    EXPECT_EQ(e.rotation->origin, want.rotation.origin);
    EXPECT_EQ(e.rotation->axis, want.rotation.axis);
    EXPECT_EQ(e.rotation->angle, want.rotation.angle);
    EXPECT_EQ(e.rotation->rescale, want.rotation.rescale);
}

TEST(ModelGeometry, AnElementWithRotationFacesAndUvIsReadWhole) {
    const ModelGeometry model = geometry_of(R"({
      "textures": {"a": "demo:blocks/x", "b": "#a"},
      "elements": [{
        "name": "lid", "from": [1, 2.5, 3], "to": [15, 8, 13], "shade": false,
        "rotation": {"origin": [8, 0, 8], "axis": "z", "angle": -22.5, "rescale": true},
        "faces": {"up": {"texture": "#b", "uv": [0, 1, 8, 9.5], "rotation": 270},
                  "north": {"texture": "a"}}}]})");
    ASSERT_EQ(model.elements.size(), 1u);
    const ModelElement& e = model.elements[0];
    expect_box(e, {"lid", vec(1, 2.5f, 3), vec(15, 8, 13), false, {vec(8, 0, 8), 2, -22.5f, true}});
    const auto& up = e.faces[static_cast<std::size_t>(Facing::up)];
    ASSERT_TRUE(up);
    EXPECT_EQ(up->texture, "b");  // without its '#'
    ASSERT_TRUE(up->uv);
    EXPECT_EQ(*up->uv, (std::array<float, 4>{0, 1, 8, 9.5f}));
    EXPECT_EQ(up->rotation, 270);
    const auto& north = e.faces[static_cast<std::size_t>(Facing::north)];
    ASSERT_TRUE(north);
    EXPECT_EQ(north->texture, "a");
    EXPECT_FALSE(north->uv);
    EXPECT_FALSE(e.faces[static_cast<std::size_t>(Facing::down)]);
    const std::vector<std::pair<std::string, std::string>> textures{{"a", "demo:blocks/x"},
                                                                    {"b", "#a"}};
    EXPECT_EQ(model.textures, textures);
    EXPECT_TRUE(model.problems.empty());
}

TEST(ModelGeometry, MissingKeysTakeVanillasDefaults) {
    const ModelGeometry model = geometry_of(R"({"elements": [{"rotation": {}}]})");
    ASSERT_EQ(model.elements.size(), 1u);
    expect_box(model.elements[0],
               {"", vec(0, 0, 0), vec(16, 16, 16), true, {vec(8, 8, 8), 1, 0, false}});
}

// Every float is Float.parseFloat of the literal (JsonUtils.getFloat through Gson's
// LazilyParsedNumber), rounded once: 1 + 2^-24 + a little is above the half-way point between
// 1 and the next float, which a double rounds down to, and a cast from it to 1.
TEST(ModelGeometry, NumbersAreFloatParseFloatOfTheLiteral) {
    const ModelGeometry model = geometry_of(R"({"elements": [
      {"from": [1e0, 0.5E1, -2e-1], "to": [1.0000000596046447755, NaN, Infinity]}]})");
    ASSERT_EQ(model.elements.size(), 1u);
    const ModelElement& e = model.elements[0];
    EXPECT_EQ(e.from, vec(1, 5, -0.2f));
    EXPECT_EQ(e.to[0], std::nextafter(1.0f, 2.0f));
    EXPECT_TRUE(std::isnan(e.to[1]));
    EXPECT_TRUE(std::isinf(e.to[2]));
}

// JsonUtils.getFloat, getBoolean and getString take only their own JSON kind (the game refuses
// the model otherwise): a numeric string, a boolean string or a number in a string's place
// leaves the default, as a list of the wrong length does. A face rotation is an int literal.
TEST(ModelGeometry, ValuesOfAnotherKindLeaveTheDefault) {
    const ModelGeometry model = geometry_of(R"({
      "textures": {"a": 1, "b": "x", "c": {"d": "e"}},
      "elements": [{
        "name": 5, "from": ["1.5", 0, 0], "to": [1, 2], "shade": "false",
        "rotation": {"origin": [1, 2, 3, 4], "axis": "X", "angle": "45", "rescale": "true"},
        "faces": {"up": {"texture": 7, "uv": ["0", 0, 8, 8], "rotation": 90.0},
                  "down": {"rotation": -90}, "west": 5, "front": {"texture": "#z"}}}]})");
    ASSERT_EQ(model.elements.size(), 1u);
    const ModelElement& e = model.elements[0];
    expect_box(e, {"", vec(0, 0, 0), vec(16, 16, 16), true, ElementRotation{}});
    const auto& up = e.faces[static_cast<std::size_t>(Facing::up)];
    ASSERT_TRUE(up);
    EXPECT_EQ(up->texture, "");
    EXPECT_FALSE(up->uv);
    EXPECT_EQ(up->rotation, 0);
    EXPECT_EQ(e.faces[static_cast<std::size_t>(Facing::down)]->rotation, 270);
    EXPECT_FALSE(e.faces[static_cast<std::size_t>(Facing::west)]);
    const std::vector<std::pair<std::string, std::string>> textures{{"b", "x"}};
    EXPECT_EQ(model.textures, textures);
}

// Gson's JsonObject keeps a key's last value (in the first one's place).
TEST(ModelGeometry, AKeyWrittenTwiceTakesItsLastValue) {
    const ModelGeometry model = geometry_of(R"({
      "textures": {"a": "first", "b": "x", "a": "last"},
      "elements": [{"from": [9, 9, 9]}],
      "elements": [{"from": [1, 1, 1], "from": [2, 2, 2],
                    "faces": {"up": {"texture": "#a", "uv": [0, 0, 1, 1], "uv": [0, 0, 2, 2]},
                              "north": {"texture": "#a"}, "north": 3}}]})");
    ASSERT_EQ(model.elements.size(), 1u);
    const ModelElement& e = model.elements[0];
    EXPECT_EQ(e.from, vec(2, 2, 2));
    EXPECT_EQ(*e.faces[static_cast<std::size_t>(Facing::up)]->uv,
              (std::array<float, 4>{0, 0, 2, 2}));
    EXPECT_FALSE(e.faces[static_cast<std::size_t>(Facing::north)]);
    const std::vector<std::pair<std::string, std::string>> textures{{"a", "last"}, {"b", "x"}};
    EXPECT_EQ(model.textures, textures);
}

// An element that is not an object keeps its index (an armature counts them), and the problems
// say what vanilla rejects, in element order.
TEST(ModelGeometry, ProblemsKeepElementOrderAndIndices) {
    const ModelGeometry model = geometry_of(R"({"elements": [
      1, {"from": [-17, 0, 0], "to": [16, 33, 16], "rotation": {"angle": 30}}, null]})");
    ASSERT_EQ(model.elements.size(), 3u);
    EXPECT_EQ(model.elements[1].from[0], -17);
    const std::vector<std::string> problems{
        "element 0 is not an object",
        "element 1: coordinate -17 is outside -16..32 (vanilla rejects the model)",
        "element 1: coordinate 33 is outside -16..32 (vanilla rejects the model)",
        "element 1: rotation angle 30 (vanilla allows only -45, -22.5, 0, 22.5, 45 and shows the "
        "missing model)",
        "element 2 is not an object"};
    EXPECT_EQ(model.problems, problems);
}

// Comments, trailing commas and a BOM do not stop the picture (the check reports them); a file
// whose top-level object cannot be read to its end has no geometry.
TEST(ModelGeometry, OnlyAFinishedTopLevelObjectHasGeometry) {
    EXPECT_EQ(geometry_of("\xEF\xBB\xBF{/* c */ \"elements\": [{},],} // end").elements.size(), 1u);
    for (const char* broken :
         {"{\"elements\": [", "", "[1]", "null", "{\"elements\": [] \"a\": 1}"})
        EXPECT_FALSE(read(broken).geometry) << broken;
    EXPECT_FALSE(read(R"({"elements": []})", false).geometry);  // not asked for
}

// The geometry's values are read for pictures only: however wrong, they add no finding to a
// model's own (only what makes the pack's rules unable to count the elements does), and the
// facts the pack rules read are the same with or without the geometry.
TEST(ModelGeometry, ReadingItAddsNoFindingToTheModel) {
    const std::string text = R"({"parent": "block/x", "textures": [["a", "b"]], "elements": [
      {"from": "x", "to": [null, {}, "1"], "rotation": null, "faces": {"up": null, "down": []},
       "shade": 1, "name": null, "color": 3}]})";
    for (const bool geometry : {false, true}) {
        const Read r = read(text, geometry);
        EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().message;
        EXPECT_EQ(r.facts.element_count, 1u);
        EXPECT_EQ(r.facts.parent, "block/x");
        EXPECT_TRUE(r.facts.problem.empty()) << r.facts.problem;
    }
    // The near miss: an element that is not an object is still the model's own finding.
    const Read wrong = read(R"({"elements": [null, 2]})");
    ASSERT_EQ(wrong.diagnostics.size(), 2u);
    EXPECT_EQ(wrong.diagnostics[0].rule, RuleId::null_value);
    EXPECT_EQ(wrong.diagnostics[1].rule, RuleId::wrong_kind);
}

// A model that cannot be read is named with the line and column of the checker's diagnostic,
// in its words, for the model itself and for a parent.
TEST(ModelGeometry, AnUnreadableModelSaysWhereInTheCheckersWords) {
    const render::ReadFile files = [](const std::string& path) -> std::optional<std::string> {
        if (path == "p/assets/demo/models/x.json") return R"({"parent": "demo:y"})";
        if (path == "p/assets/demo/models/y.json") return "{\n  \"elements\": [";
        if (path == "p/assets/demo/models/z.json") return "[]";
        return std::nullopt;
    };
    const render::ModelResolution child =
        render::resolve_model("p/assets/demo/models/x.json", "p/", files);
    ASSERT_TRUE(child.model);
    const std::vector<std::string> notes{
        "parent p/assets/demo/models/y.json:2:16: the file ends inside the elements list: its `[` "
        "is never closed"};
    EXPECT_EQ(child.model->notes, notes);
    EXPECT_EQ(
        render::resolve_model("p/assets/demo/models/y.json", "p/", files).error,
        "p/assets/demo/models/y.json:2:16: the file ends inside the elements list: its `[` is "
        "never closed");
    EXPECT_EQ(render::resolve_model("p/assets/demo/models/z.json", "p/", files).error,
              "p/assets/demo/models/z.json:1:1: the top-level value is an array, not an object");
}

}  // namespace
}  // namespace armlint
