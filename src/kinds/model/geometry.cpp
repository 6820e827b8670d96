#include "kinds/model/geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/java_numbers.hpp"
#include "kinds/model/grammar.hpp"

namespace armlint::model {

namespace {

// JsonUtils.getFloat: the number's JsonPrimitive holds a LazilyParsedNumber, whose floatValue is
// Float.parseFloat of the literal (rounded once, straight to float).
float model_float(const json::Scalar& value) {
    return java_parse_float(value.text).value_or(java_double_to_float(value.number));
}

// How many numbers each list of numbers holds; anything else leaves its default.
std::size_t numbers_wanted(Node list) {
    return list == Node::uv ? 4 : 3;
}

}  // namespace

void GeometryReader::field(const Field& field) {
    switch (node_of(field.value)) {
        case Node::elements:
            model_.elements.clear();
            model_.problems.clear();
            break;
        case Node::textures:
            model_.textures.clear();
            break;
        case Node::name:
            element_.name.clear();
            break;
        case Node::from:
            element_.from = ModelElement{}.from;
            break;
        case Node::to:
            element_.to = ModelElement{}.to;
            break;
        case Node::element_rotation:
            element_.rotation.reset();
            break;
        case Node::shade:
            element_.shade = true;
            break;
        case Node::faces:
            element_.faces = {};
            break;
        case Node::face:
            facing_ = static_cast<std::size_t>(
                std::find(kFacingNames.begin(), kFacingNames.end(), field.key) -
                kFacingNames.begin());
            element_.faces[facing_].reset();
            break;
        case Node::origin:
            rotation_.origin = ElementRotation{}.origin;
            break;
        case Node::axis:
            rotation_.axis = ElementRotation{}.axis;
            break;
        case Node::angle:
            rotation_.angle = 0;
            break;
        case Node::rescale:
            rotation_.rescale = false;
            break;
        case Node::face_texture:
            face_.texture.clear();
            break;
        case Node::uv:
            face_.uv.reset();
            break;
        case Node::face_rotation:
            face_.rotation = 0;
            break;
        default:
            break;
    }
}

void GeometryReader::map_key(const json::Frame& frame, std::string_view key) {
    if (node_of(frame.node) == Node::textures) texture_variable_ = key;
}

void GeometryReader::open(const json::Frame& frame, std::size_t elements_seen) {
    switch (node_of(frame.node)) {
        case Node::element:
            fill_elements(elements_seen - 1);
            element_ = ModelElement{};
            break;
        case Node::element_rotation:
            rotation_ = ElementRotation{};
            break;
        case Node::face:
            face_ = ModelFace{};
            break;
        case Node::from:
        case Node::to:
        case Node::origin:
        case Node::uv:
            numbers_read_ = 0;
            break;
        default:
            break;
    }
}

void GeometryReader::scalar(NodeId slot, const json::Scalar& value) {
    switch (node_of(slot)) {
        case Node::coordinate:
        case Node::uv_coordinate:
            if (numbers_read_ < numbers_.size()) numbers_[numbers_read_] = model_float(value);
            ++numbers_read_;
            break;
        case Node::texture_value: {
            auto known = std::find_if(model_.textures.begin(), model_.textures.end(),
                                      [&](const auto& e) { return e.first == texture_variable_; });
            if (known != model_.textures.end()) {
                known->second = value.text;
            } else {
                model_.textures.emplace_back(texture_variable_, value.text);
            }
            break;
        }
        case Node::name:
            element_.name = value.text;
            break;
        case Node::axis:
            // Any other string reads as y here; the game refuses it.
            rotation_.axis = value.value_index == 0 ? 0 : value.value_index == 2 ? 2 : 1;
            break;
        case Node::angle:
            rotation_.angle = model_float(value);
            break;
        case Node::rescale:
            rotation_.rescale = value.text == "true";
            break;
        case Node::shade:
            element_.shade = value.text == "true";
            break;
        case Node::face_texture:
            face_.texture = value.text;
            if (face_.texture.starts_with('#')) face_.texture.erase(0, 1);
            break;
        case Node::face_rotation:
            // An integer literal, turned into 0..270 in steps of 90 (the game refuses any other).
            if (const std::optional<std::int32_t> degrees = java_parse_int(value.text)) {
                face_.rotation = ((*degrees / 90) % 4 + 4) % 4 * 90;
            }
            break;
        default:
            break;
    }
}

void GeometryReader::close(const json::Frame& frame) {
    const Node node = node_of(frame.node);
    const std::size_t wanted = numbers_wanted(node);
    const bool numbers_ok = frame.count == wanted && numbers_read_ == wanted;
    switch (node) {
        case Node::root:
            complete_ = true;
            break;
        case Node::elements:
            fill_elements(frame.count);
            break;
        case Node::element:
            finish_element();
            break;
        case Node::element_rotation:
            element_.rotation = rotation_;
            break;
        case Node::face:
            element_.faces[facing_] = face_;
            break;
        case Node::from:
            if (numbers_ok) std::copy_n(numbers_.begin(), 3, element_.from.begin());
            break;
        case Node::to:
            if (numbers_ok) std::copy_n(numbers_.begin(), 3, element_.to.begin());
            break;
        case Node::origin:
            if (numbers_ok) std::copy_n(numbers_.begin(), 3, rotation_.origin.begin());
            break;
        case Node::uv:
            if (numbers_ok) face_.uv = numbers_;
            break;
        default:
            break;
    }
}

void GeometryReader::fill_elements(std::size_t count) {
    while (model_.elements.size() < count) {
        model_.problems.push_back(
            fmt::format("element {} is not an object", model_.elements.size()));
        model_.elements.emplace_back();
    }
}

void GeometryReader::finish_element() {
    const std::size_t index = model_.elements.size();
    for (int i = 0; i < 3; ++i) {
        for (float v : {element_.from[i], element_.to[i]}) {
            // BlockPart.Deserializer rejects coordinates outside [-16, 32].
            if (v < -16 || v > 32) {
                model_.problems.push_back(fmt::format(
                    "element {}: coordinate {} is outside -16..32 (vanilla rejects the model)",
                    index, v));
            }
        }
    }
    if (element_.rotation) {
        // BlockPart.Deserializer.parseAngle accepts only these five angles.
        const float a = element_.rotation->angle;
        if (a != 0 && std::fabs(a) != 22.5f && std::fabs(a) != 45) {
            model_.problems.push_back(fmt::format(
                "element {}: rotation angle {} (vanilla allows only -45, -22.5, 0, 22.5, 45 and "
                "shows the missing model)",
                index, a));
        }
    }
    model_.elements.push_back(std::move(element_));
}

}  // namespace armlint::model
