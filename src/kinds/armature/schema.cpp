// `armlint schema`: the grammar table written out as JSON Schema draft-07, node by node. Every
// fact comes from src/kinds/armature/grammar.cpp; this file only decides how each fact is spelled
// in JSON Schema and in the editor extensions VS Code (markdownDescription, enumDescriptions,
// defaultSnippets, patternErrorMessage) and JetBrains IDEs (x-intellij-enum-metadata) read.
//
// The rule for every constraint: the schema may reject a file only where armlint reports an
// error or a warning, never a file armlint accepts without either.
#include "armlint/schema.hpp"

#include <rapidjson/memorystream.h>
#include <rapidjson/prettywriter.h>
#include <rapidjson/reader.h>
#include <rapidjson/stringbuffer.h>

#include <stdexcept>
#include <string>

#include "armlint/armature_grammar.hpp"

namespace armlint {

namespace {

using Writer = rapidjson::PrettyWriter<rapidjson::StringBuffer>;
using armature::Node;

const NodeSpec& node_spec(NodeId node) {
    return armature::grammar().node(node);
}

void key(Writer& w, std::string_view k) {
    w.Key(k.data(), static_cast<rapidjson::SizeType>(k.size()));
}

void string(Writer& w, std::string_view s) {
    w.String(s.data(), static_cast<rapidjson::SizeType>(s.size()));
}

void member(Writer& w, std::string_view k, std::string_view value) {
    key(w, k);
    string(w, value);
}

// Copies JSON text from the table (a default, examples, a snippet body) into the output, event
// by event: the reader drives the writer directly, so no document is built.
void json_text(Writer& w, std::string_view k, std::string_view text) {
    if (text.empty()) return;
    key(w, k);
    rapidjson::MemoryStream in(text.data(), text.size());
    rapidjson::Reader reader;
    if (!reader.Parse<rapidjson::kParseFullPrecisionFlag>(in, w)) {
        throw std::logic_error("grammar table: invalid JSON text: " + std::string(text));
    }
}

void write_node(Writer& w, NodeId node);

void write_docs(Writer& w, const NodeSpec& spec) {
    member(w, "description", spec.description);
    // Editors show markdownDescription instead of description, so it repeats the sentence.
    std::string markdown(spec.description);
    if (!spec.markdown.empty()) markdown.append("\n\n").append(spec.markdown);
    member(w, "markdownDescription", markdown);
}

// Expected keys are listed as required too: armlint warns when one is missing, and editors show
// a schema violation as a warning. Every key Forge does not read is a warning (K102), so the
// objects are closed and editors flag typos.
void write_object_body(Writer& w, const NodeSpec& spec) {
    member(w, "type", "object");
    key(w, "properties");
    w.StartObject();
    for (const Field& f : spec.fields) {
        key(w, f.key);
        write_node(w, f.value);
    }
    w.EndObject();
    key(w, "required");
    w.StartArray();
    for (const Field& f : spec.fields) {
        if (f.presence != Presence::optional) string(w, f.key);
    }
    w.EndArray();
    // Keys starting with kCommentKeyPrefix are comments, which armlint accepts without a warning.
    key(w, "patternProperties");
    w.StartObject();
    key(w, std::string("^") + std::string(kCommentKeyPrefix));
    w.StartObject();
    member(w, "description", "A comment: Forge ignores every key it does not know.");
    w.EndObject();
    w.EndObject();
    key(w, "additionalProperties");
    w.Bool(false);
}

// Only the object form of a map: Gson's [[key, value], ...] pairs are a warning (K106).
void write_map(Writer& w, const NodeSpec& spec) {
    member(w, "type", "object");
    key(w, "propertyNames");
    w.StartObject();
    member(w, "description", spec.key_description);
    if (spec.key_pattern != nullptr) {
        member(w, "pattern", spec.key_pattern->regex);
        member(w, "patternErrorMessage", spec.key_pattern->message);
    }
    w.EndObject();
    key(w, "additionalProperties");
    write_node(w, spec.element);
}

void write_list(Writer& w, const NodeSpec& spec) {
    member(w, "type", "array");
    key(w, "items");
    write_node(w, spec.element);
    if (spec.min_items > 0) {
        key(w, "minItems");
        w.Uint(spec.min_items);
    }
    if (spec.max_items != kUnbounded) {
        key(w, "maxItems");
        w.Uint(spec.max_items);
    }
}

// A quoted number is only a warning (K108), so "number" alone is right.
void write_number(Writer& w, const NodeSpec& spec) {
    member(w, "type", "number");
    if (!spec.range) return;
    key(w, spec.range->minimum_exclusive ? "exclusiveMinimum" : "minimum");
    w.Double(spec.range->minimum);
    key(w, spec.range->maximum_exclusive ? "exclusiveMaximum" : "maximum");
    w.Double(spec.range->maximum);
}

void write_enum(Writer& w, const NodeSpec& spec) {
    member(w, "type", "string");
    key(w, "enum");
    w.StartArray();
    for (std::string_view v : spec.values)
        string(w, v);
    w.EndArray();
    key(w, "enumDescriptions");
    w.StartArray();
    for (std::string_view d : spec.value_docs)
        string(w, d);
    w.EndArray();
    key(w, "x-intellij-enum-metadata");
    w.StartObject();
    for (std::size_t i = 0; i < spec.values.size(); ++i) {
        key(w, spec.values[i]);
        w.StartObject();
        member(w, "description", spec.value_docs[i]);
        w.EndObject();
    }
    w.EndObject();
}

void write_text(Writer& w, const NodeSpec& spec) {
    member(w, "type", "string");
    if (spec.pattern == nullptr) return;
    member(w, "pattern", spec.pattern->regex);
    member(w, "patternErrorMessage", spec.pattern->message);
}

void write_snippets(Writer& w, const NodeSpec& spec) {
    if (spec.snippets.empty()) return;
    key(w, "defaultSnippets");
    w.StartArray();
    for (const Snippet& s : spec.snippets) {
        w.StartObject();
        member(w, "label", s.label);
        member(w, "description", s.description);
        json_text(w, "body", s.body);
        w.EndObject();
    }
    w.EndArray();
}

// The keywords of one node's schema, without the braces (the root wraps its own).
void write_structure(Writer& w, const NodeSpec& spec) {
    switch (spec.shape) {
        case Shape::object:
            write_object_body(w, spec);
            return;
        case Shape::map:
            write_map(w, spec);
            return;
        case Shape::list:
            write_list(w, spec);
            return;
        case Shape::number:
            write_number(w, spec);
            return;
        case Shape::boolean:
            member(w, "type", "boolean");  // "true" as a string is a warning (C302)
            return;
        case Shape::enumeration:
            write_enum(w, spec);
            return;
        case Shape::text:
            write_text(w, spec);
            return;
        case Shape::tagged:  // (ASMs only, which have no schema yet): a string or an array
            w.Key("type");
            w.StartArray();
            w.String("string");
            w.String("array");
            w.EndArray();
            return;
        case Shape::any:
            return;  // armlint never reads the value, so any JSON value is fine
    }
}

void write_node(Writer& w, NodeId node) {
    const NodeSpec& spec = node_spec(node);
    w.StartObject();
    write_docs(w, spec);
    write_structure(w, spec);
    json_text(w, "default", spec.default_json);
    json_text(w, "examples", spec.examples_json);
    write_snippets(w, spec);
    w.EndObject();
}

// An animation state machine kept under armatures/ is not checked as an armature (S011, an
// info), so the armature grammar applies only when the file is not one.
void write_asm_condition(Writer& w) {
    key(w, "if");
    w.StartObject();
    key(w, "not");
    w.StartObject();
    key(w, "required");
    w.StartArray();
    const NodeId root = armature::id(Node::root);
    const auto& grammar = armature::grammar();
    string(w, node_spec(root).fields[grammar.field_index(root, armature::id(Node::joint_map))].key);
    w.EndArray();
    w.EndObject();
    key(w, "anyOf");
    w.StartArray();
    for (std::string_view k : armature::kAsmRootKeys) {
        w.StartObject();
        key(w, "required");
        w.StartArray();
        string(w, k);
        w.EndArray();
        w.EndObject();
    }
    w.EndArray();
    w.EndObject();
    key(w, "then");
    w.StartObject();
    member(w, "description",
           "An animation state machine, not an armature: armlint reports it (S011) and checks "
           "nothing else, and neither does this schema.");
    w.EndObject();
}

}  // namespace

std::string armature_schema() {
    rapidjson::StringBuffer buffer;
    Writer w(buffer);
    w.SetIndent(' ', 2);
    const NodeSpec& root = node_spec(armature::id(Node::root));
    w.StartObject();
    member(w, "$schema", "http://json-schema.org/draft-07/schema#");
    member(w, "$id", kSchemaId);
    member(w, "title", "Forge 1.12.2 armature file");
    write_docs(w, root);
    member(w, "type", "object");
    write_asm_condition(w);
    key(w, "else");
    w.StartObject();
    write_object_body(w, root);
    w.EndObject();
    write_snippets(w, root);
    w.EndObject();
    return std::string(buffer.GetString(), buffer.GetSize()) + "\n";
}

}  // namespace armlint
