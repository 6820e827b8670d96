#include "lsp/grammar_hover.hpp"

#include "armlint/rules.hpp"
#include "lsp/grammar_path.hpp"

namespace armlint::lsp {

namespace {

std::string_view presence_words(Presence p) {
    switch (p) {
        case Presence::required:
            return "required";
        case Presence::expected:
            return "expected: armlint warns when it is missing";
        case Presence::optional:
            return "optional";
    }
    return {};
}

std::string documentation(const NodeSpec& spec) {
    return std::string(spec.markdown.empty() ? spec.description : spec.markdown);
}

std::string key_hover(const Grammar& grammar, NodeId container, const std::string& key) {
    const NodeSpec& spec = grammar.node(container);
    if (spec.shape == Shape::map) {
        return "`" + key + "`: " + std::string(spec.key_description) + "\n\n" +
               documentation(grammar.node(spec.element));
    }
    const Field* field = grammar.find_field(container, key);
    if (field == nullptr) {
        return "`" + key + "` is not a key Forge reads in a " + std::string(spec.label) +
               ": it is ignored (armlint reports it, " +
               std::string(rule_info(RuleId::unknown_key).code) + ").";
    }
    const NodeSpec& value = grammar.node(field->value);
    std::string text = "**`" + key + "`** (" + std::string(value.label) + ", " +
                       std::string(presence_words(field->presence)) + ")\n\n" +
                       documentation(value);
    if (!field->forge_when_missing.empty()) {
        text += "\n\nWhen it is missing: " + std::string(field->forge_when_missing);
    }
    return text;
}

std::string value_hover(const NodeSpec& spec, const std::string& value) {
    for (std::size_t i = 0; i < spec.values.size() && i < spec.value_docs.size(); ++i) {
        if (spec.values[i] == value) {
            return "`" + value + "`: " + std::string(spec.value_docs[i]) + "\n\n" +
                   documentation(spec);
        }
    }
    return documentation(spec);
}

}  // namespace

std::optional<std::string> grammar_hover(const Grammar& grammar, const Cursor& cursor) {
    if (cursor.on == Cursor::On::key && !cursor.path.empty()) {
        const std::vector<PathStep> to_container(cursor.path.begin(), cursor.path.end() - 1);
        const std::optional<NodeId> container = node_at(grammar, to_container);
        if (!container) return std::nullopt;
        const Shape shape = grammar.node(*container).shape;
        if (shape != Shape::object && shape != Shape::map) return std::nullopt;
        return key_hover(grammar, *container, cursor.text);
    }
    if (cursor.on == Cursor::On::value) {
        const std::optional<NodeId> node = node_at(grammar, cursor.path);
        if (!node) return std::nullopt;
        std::string text = value_hover(grammar.node(*node), cursor.text);
        if (text.empty()) return std::nullopt;
        return text;
    }
    return std::nullopt;
}

}  // namespace armlint::lsp
