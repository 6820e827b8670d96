// A model's geometry as the model walker meets it, for pictures (CheckOptions::
// build_model_geometry): the elements with their boxes, rotations and faces, and the texture
// variables, read as Minecraft 1.12.2 reads them (ModelBlock, BlockPart, BlockPartFace). A key
// written twice takes its last value, as Gson's JsonObject keeps it; a value of another JSON kind
// than the game's getter takes leaves the default (the game refuses such a model; the picture
// draws what it can, and the problems say what vanilla rejects).
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "armlint/block_model.hpp"
#include "armlint/grammar.hpp"
#include "json/frame.hpp"
#include "json/walker_core.hpp"

namespace armlint::model {

class GeometryReader {
  public:
    // A key of a fixed object: its value replaces an earlier copy's.
    void field(const Field& field);
    void map_key(const json::Frame& frame, std::string_view key);
    // `elements_seen`: how many values the elements list has had, this one included.
    void open(const json::Frame& frame, std::size_t elements_seen);
    void scalar(NodeId slot, const json::Scalar& value);
    void close(const json::Frame& frame);

    // The whole top-level object was read: the geometry is the model's.
    bool complete() const { return complete_; }
    ModelGeometry take() { return std::move(model_); }

  private:
    // Non-objects in the elements list up to `count` values: empty elements, so that later
    // indices stay the model's.
    void fill_elements(std::size_t count);
    void finish_element();

    ModelGeometry model_;
    ModelElement element_;
    ElementRotation rotation_;
    ModelFace face_;
    std::size_t facing_ = 0;
    std::string texture_variable_;  // the textures key whose value comes next
    std::array<float, 4> numbers_{};
    std::size_t numbers_read_ = 0;  // numbers of the open from, to, origin or uv list
    bool complete_ = false;
};

}  // namespace armlint::model
