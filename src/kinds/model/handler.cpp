#include "kinds/model/handler.hpp"

#include "armlint/utf8.hpp"

namespace armlint::model {

void Handler::field(json::Frame& frame, const Field& field, bool) {
    if (geometry_) geometry_->field(field);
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

void Handler::open(json::Frame& frame) {
    if (!geometry_) return;
    const json::Frame* list = walker_.parent_of_top();
    geometry_->open(frame, list != nullptr ? list->count : 0);
}

void Handler::scalar(NodeId slot, const json::Scalar& value) {
    if (node_of(slot) != Node::parent) {
        if (geometry_) geometry_->scalar(slot, value);
        return;
    }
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
    if (geometry_) geometry_->close(frame);
}

std::optional<ModelGeometry> Handler::take_geometry() {
    if (!geometry_ || !geometry_->complete()) return std::nullopt;
    return geometry_->take();
}

}  // namespace armlint::model
