#include "kinds/model/handler.hpp"

#include "armlint/utf8.hpp"

namespace armlint::model {

void Handler::field(json::Frame& frame, const Field& field, bool) {
    if (node_of(frame.node) != Node::root) return;
    const Span key = Span::string_token(walker_.offset());
    if (node_of(field.value) == Node::elements) {
        // The last copy wins; a later `elements` that is not a list leaves none.
        facts_.has_elements = true;
        facts_.element_count = 0;
        facts_.elements_span = key;
    } else if (node_of(field.value) == Node::parent) {
        facts_.parent.reset();
        facts_.parent_span = key;
    }
}

void Handler::scalar(NodeId slot, const json::Scalar& value) {
    if (node_of(slot) != Node::parent) return;
    facts_.parent_span = value.span;
    if (value.kind == json::JsonKind::string) {
        facts_.parent = valid_utf8(value.text);  // as Gson decodes it
    } else if (facts_.problem.empty()) {
        facts_.problem = "its `parent` is not a string";
        facts_.problem_span = value.span;
    }
}

void Handler::close(const json::Frame& frame) {
    if (node_of(frame.node) == Node::elements) facts_.element_count = frame.count;
}

}  // namespace armlint::model
