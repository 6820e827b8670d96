// schemas/armature.schema.json is `armlint schema`, byte for byte, and that output is the grammar
// table: the same keys, kinds, required keys and enums. Its bounds and the ASM keys agree with
// what the checker does. tests/schema_validate.py (ctest SchemaValidatesSamples) validates the
// samples against the schema with Python's jsonschema.
#include "armlint/schema.hpp"

#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cmath>
#include <string>

#include "armlint/armature_grammar.hpp"
#include "armlint/rules.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

using armature::Node;
using testing::check_text;

const NodeSpec& node_spec(NodeId node) {
    return armature::grammar().node(node);
}
const NodeSpec& node_spec(Node node) {
    return armature::spec(node);
}

TEST(Schema, CommittedFileIsTheOutputOfArmlintSchema) {
    const auto run = testing::run_armlint({"schema"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(run.err, "");
    EXPECT_EQ(run.out, armature_schema());
    const std::string committed =
        testing::read_file(testing::source_dir() + "/schemas/armature.schema.json");
    EXPECT_TRUE(committed == run.out)
        << "schemas/armature.schema.json is out of date; regenerate it with\n"
           "  ./build/armlint schema > schemas/armature.schema.json";
}

// Walks one node of the generated schema next to the grammar table.
void expect_node(const rapidjson::Value& s, NodeId node, const std::string& where);

std::string type_of(Shape shape) {
    switch (shape) {
        case Shape::object:
        case Shape::map:
            return "object";
        case Shape::list:
            return "array";
        case Shape::number:
            return "number";
        case Shape::boolean:
            return "boolean";
        case Shape::enumeration:
        case Shape::text:
            return "string";
        case Shape::tagged:  // not in the armature grammar
            return "string or array";
        case Shape::any:
            return "";
    }
    return "";
}

void expect_object(const rapidjson::Value& s, const NodeSpec& spec, const std::string& where) {
    ASSERT_TRUE(s.HasMember("properties") && s.HasMember("required")) << where;
    const auto& properties = s["properties"];
    EXPECT_EQ(properties.MemberCount(), spec.fields.size()) << where;
    std::vector<std::string> required;
    for (const Field& f : spec.fields) {
        const std::string key(f.key);
        if (f.presence != Presence::optional) required.push_back(key);
        ASSERT_TRUE(properties.HasMember(key.c_str())) << where << ": no " << key;
        expect_node(properties[key.c_str()], f.value, where + "/" + key);
    }
    std::vector<std::string> listed;
    for (const auto& r : s["required"].GetArray())
        listed.emplace_back(r.GetString());
    EXPECT_EQ(listed, required) << where;
    ASSERT_TRUE(s.HasMember("additionalProperties")) << where;
    EXPECT_TRUE(s["additionalProperties"].IsFalse()) << where;
}

void expect_map(const rapidjson::Value& s, const NodeSpec& spec, const std::string& where) {
    ASSERT_TRUE(s.HasMember("propertyNames") && s.HasMember("additionalProperties")) << where;
    const auto& names = s["propertyNames"];
    EXPECT_EQ(names.HasMember("pattern"), spec.key_pattern != nullptr) << where;
    if (names.HasMember("pattern")) {
        EXPECT_EQ(names["pattern"].GetString(), spec.key_pattern->regex) << where;
    }
    expect_node(s["additionalProperties"], spec.element, where + "/*");
}

void expect_list(const rapidjson::Value& s, const NodeSpec& spec, const std::string& where) {
    ASSERT_TRUE(s.HasMember("items")) << where;
    EXPECT_EQ(s.HasMember("minItems") ? s["minItems"].GetUint() : 0u, spec.min_items) << where;
    EXPECT_EQ(s.HasMember("maxItems") ? s["maxItems"].GetUint() : kUnbounded, spec.max_items)
        << where;
    expect_node(s["items"], spec.element, where + "/0");
}

void expect_enum(const rapidjson::Value& s, const NodeSpec& spec, const std::string& where) {
    ASSERT_TRUE(s.HasMember("enum") && s.HasMember("enumDescriptions")) << where;
    ASSERT_EQ(s["enum"].Size(), spec.values.size()) << where;
    ASSERT_EQ(s["enumDescriptions"].Size(), spec.values.size()) << where;
    for (rapidjson::SizeType i = 0; i < s["enum"].Size(); ++i) {
        EXPECT_EQ(s["enum"][i].GetString(), spec.values[i]) << where;
        EXPECT_NE(std::string(s["enumDescriptions"][i].GetString()), "") << where;
    }
}

void expect_node(const rapidjson::Value& s, NodeId node, const std::string& where) {
    const NodeSpec& spec = node_spec(node);
    ASSERT_TRUE(s.IsObject()) << where;
    ASSERT_TRUE(s.HasMember("description") && s.HasMember("markdownDescription")) << where;
    EXPECT_EQ(s["description"].GetString(), spec.description) << where;
    const std::string type = type_of(spec.shape);
    EXPECT_EQ(s.HasMember("type") ? s["type"].GetString() : "", type) << where;
    if (spec.shape == Shape::object) expect_object(s, spec, where);
    if (spec.shape == Shape::map) expect_map(s, spec, where);
    if (spec.shape == Shape::list) expect_list(s, spec, where);
    if (spec.shape == Shape::enumeration) expect_enum(s, spec, where);
    if (spec.range) {
        EXPECT_TRUE(s.HasMember("minimum") || s.HasMember("exclusiveMinimum")) << where;
        EXPECT_TRUE(s.HasMember("maximum") || s.HasMember("exclusiveMaximum")) << where;
    }
}

TEST(Schema, HasTheKeysKindsRequiredKeysAndEnumsOfTheGrammarTable) {
    rapidjson::Document schema;
    schema.Parse<rapidjson::kParseFullPrecisionFlag>(armature_schema().c_str());
    ASSERT_FALSE(schema.HasParseError());
    EXPECT_STREQ(schema["$schema"].GetString(), "http://json-schema.org/draft-07/schema#");
    EXPECT_EQ(schema["$id"].GetString(), kSchemaId);
    // The armature grammar is the `else` of the animation state machine condition.
    ASSERT_TRUE(schema.HasMember("if") && schema.HasMember("else"));
    rapidjson::Value armature(schema["else"], schema.GetAllocator());
    armature.AddMember("description", schema["description"], schema.GetAllocator());
    armature.AddMember("markdownDescription", schema["markdownDescription"], schema.GetAllocator());
    expect_node(armature, armature::id(Node::root), "");
}

TEST(Schema, EveryNodeIsDocumented) {
    for (const NodeSpec& spec : armature::grammar().nodes) {
        if (spec.node == armature::id(Node::ignored)) continue;
        EXPECT_FALSE(spec.description.empty()) << spec.label;
        EXPECT_FALSE(spec.markdown.empty()) << spec.label;
        EXPECT_EQ(spec.value_docs.size(), spec.values.size()) << spec.label;
        if (spec.pattern) {
            EXPECT_FALSE(spec.pattern->message.empty()) << spec.label;
        }
        if (spec.key_pattern) {
            EXPECT_FALSE(spec.key_pattern->message.empty()) << spec.label;
        }
    }
}

// The schema applies the armature grammar only to files that are not state machines; the checker
// must recognise exactly the same files (rule S011), or the two disagree.
TEST(Schema, AsmKeysAreTheOnesTheCheckerRecognises) {
    for (std::string_view key : armature::kAsmRootKeys) {
        const auto checked = check_text("{\"" + std::string(key) + "\": [], \"clips\": {}}");
        EXPECT_EQ(checked.with_code("S011").size(), 1u) << key << "\n" << checked.describe();
        // Checked as a state machine: only syntax, key and state machine rules, no armature ones.
        for (const Diagnostic& d : checked.diagnostics) {
            const char family = rule_info(d.rule).code[0];
            EXPECT_TRUE(family == 'S' || family == 'K' || family == 'A') << key << "\n"
                                                                         << checked.describe();
        }
    }
    const auto other = check_text(R"({"state": [], "clips": {}})");
    EXPECT_TRUE(other.with_code("S011").empty()) << other.describe();
}

TEST(Schema, DollarSchemaKeyIsAcceptedWithoutWarning) {
    const std::string doc = "{\"$schema\": \"" + std::string(kSchemaId) +
                            "\", \"joints\": {\"a\": {\"0\": [1]}}, \"clips\": {\"c\": {\"loop\": "
                            "true, \"joint_clips\": {\"a\": []}, \"events\": {}}}}";
    const auto checked = check_text(doc);
    EXPECT_EQ(checked.count(Severity::error) + checked.count(Severity::warning), 0u)
        << checked.describe();
    const std::string fan = testing::read_file(testing::source_dir() + "/samples/good/fan.json");
    EXPECT_NE(fan.find("\"$schema\": \"" + std::string(kSchemaId) + "\""), std::string::npos);
}

// A document whose only weight (or sample) is `number`, as the shortest decimal of the double.
std::string with_number(Node node, double number) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", number);
    const std::string weight = node == Node::weight ? text : "1";
    const std::string sample = node == Node::sample ? text : "0";
    return "{\"joints\": {\"a\": {\"0\": [" + weight + "]}}, \"clips\": {\"c\": {\"loop\": true, " +
           "\"joint_clips\": {\"a\": [{\"variable\": \"offset_x\", \"type\": \"uniform\", " +
           "\"interpolation\": \"nearest\", \"samples\": [" + sample + "]}]}, \"events\": {}}}}";
}

bool checker_accepts(Node node, double number) {
    const auto checked = check_text(with_number(node, number));
    return checked.count(Severity::error) + checked.count(Severity::warning) == 0;
}

// At each bound of the table, the checker's verdict flips exactly where the schema's does.
TEST(Schema, NumberBoundsAreWhereTheCheckerChangesItsVerdict) {
    for (Node node : {Node::weight, Node::sample}) {
        const NumberRange range = *node_spec(node).range;
        const double below_min = std::nextafter(range.minimum, -INFINITY);
        const double above_min = std::nextafter(range.minimum, INFINITY);
        const double below_max = std::nextafter(range.maximum, -INFINITY);
        const double above_max = std::nextafter(range.maximum, INFINITY);
        const std::string label(node_spec(node).label);
        EXPECT_FALSE(checker_accepts(node, below_min)) << label;
        EXPECT_EQ(checker_accepts(node, range.minimum), !range.minimum_exclusive) << label;
        EXPECT_TRUE(checker_accepts(node, above_min)) << label;
        EXPECT_TRUE(checker_accepts(node, below_max)) << label;
        EXPECT_EQ(checker_accepts(node, range.maximum), !range.maximum_exclusive) << label;
        EXPECT_FALSE(checker_accepts(node, above_max)) << label;
    }
}

}  // namespace
}  // namespace armlint
