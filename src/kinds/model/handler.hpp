// What armlint learns from a block model while walking it: the `parent` and the `elements`
// count, with their spans (ModelFacts), and when pictures ask, its geometry (GeometryReader). Why
// a model cannot be counted comes from the errors the generic walker reports (not JSON, a wrong
// kind), which check_model turns into the facts' `problem`.
#pragma once

#include <optional>

#include "armlint/facts.hpp"
#include "json/walker.hpp"
#include "kinds/model/geometry.hpp"
#include "kinds/model/grammar.hpp"

namespace armlint::model {

class Handler : public json::KindHandler {
  public:
    Handler(json::WalkerCore& walker, bool read_geometry) : json::KindHandler(walker) {
        if (read_geometry) geometry_.emplace();
    }

    void field(json::Frame& frame, const Field& field, bool duplicate);
    void map_key(json::Frame& frame, std::string_view key, json::KeyEntry&, bool, bool) {
        if (geometry_) geometry_->map_key(frame, key);
    }
    void open(json::Frame& frame);
    void scalar(NodeId slot, const json::Scalar& value);
    void close(const json::Frame& frame);
    // Only the geometry reads a model's coordinates: a check leaves them to the walker.
    bool reads_number_lists() const { return geometry_.has_value(); }
    bool keeps_list_numbers() const { return geometry_.has_value(); }

    ModelFacts take_facts() { return std::move(facts_); }
    // The geometry, when asked for and the top-level object was read to its end.
    std::optional<ModelGeometry> take_geometry();

  private:
    ModelFacts facts_;
    std::optional<GeometryReader> geometry_;
};

}  // namespace armlint::model
