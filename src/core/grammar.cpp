#include "armlint/grammar.hpp"

#include "core/same_text.hpp"

namespace armlint {

const Field* Grammar::find_field(NodeId object, std::string_view key) const {
    for (const Field& f : node(object).fields) {
        if (same_text(f.key, key)) return &f;
    }
    return nullptr;
}

int Grammar::field_index(NodeId object, NodeId value) const {
    const auto fields = node(object).fields;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].value == value) return static_cast<int>(i);
    }
    return -1;
}

std::string_view Grammar::key_of(NodeId object, NodeId value) const {
    return node(object).fields[static_cast<std::size_t>(field_index(object, value))].key;
}

int Grammar::find_form(NodeId tagged, std::string_view head) const {
    const auto forms = node(tagged).forms;
    for (std::size_t i = 0; i < forms.size(); ++i) {
        const TaggedForm& f = forms[i];
        if (f.head_pattern != nullptr ? f.head_pattern->matches(head) : f.head == head) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

}  // namespace armlint
