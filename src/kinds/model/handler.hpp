// What armlint learns from a block model while walking it: the `parent` and the `elements`
// count, with their spans (ModelFacts). Why a model cannot be counted comes from the errors the
// generic walker reports (not JSON, a wrong kind), which check_model turns into the facts'
// `problem`.
#pragma once

#include "armlint/facts.hpp"
#include "armlint/model_grammar.hpp"
#include "json/walker.hpp"

namespace armlint::model {

class Handler : public json::KindHandler {
  public:
    explicit Handler(json::WalkerCore& walker) : json::KindHandler(walker) {}

    void field(json::Frame& frame, const Field& field, bool duplicate);
    void scalar(NodeId slot, const json::Scalar& value);
    void close(const json::Frame& frame);

    ModelFacts take_facts() { return std::move(facts_); }

  private:
    ModelFacts facts_;
};

}  // namespace armlint::model
