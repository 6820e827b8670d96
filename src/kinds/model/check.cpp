#include "kinds/model/check.hpp"

#include "json/chunked_stream.hpp"
#include "json/walker.hpp"
#include "kinds/model/grammar.hpp"
#include "kinds/model/handler.hpp"

namespace armlint::model {

namespace {

// The errors that make Minecraft refuse a model, the only findings of a model's own: the first
// of them also says why its elements cannot be counted. `policy` is the file's: a rule it turns
// off stays off.
constexpr RuleId kModelErrors[] = {RuleId::not_json,
                                   RuleId::empty_document,
                                   RuleId::top_level_not_object,
                                   RuleId::comment_after_value,
                                   RuleId::trailing_comma,
                                   RuleId::null_value,
                                   RuleId::wrong_kind,
                                   RuleId::deep_nesting,
                                   RuleId::non_standard_literal};

FileRules model_errors(const FileRules* policy = nullptr) {
    FileRules rules = policy ? *policy : FileRules();
    for (const Rule& r : all_rules()) {
        // The pack rules that judge a model (M604) stay as the policy has them.
        if (policy == nullptr || r.kind != RuleKind::pack) rules.turn_off(r.id);
    }
    for (RuleId id : kModelErrors) {
        if (policy == nullptr || policy->severity(id)) rules.set(id, Severity::error);
    }
    return rules;
}

}  // namespace

FileCheck check(Source& source, const json::LenientReading* lenient, const CheckOptions& options) {
    DiagnosticSink errors(model_errors(), 1);
    json::ChunkedStream stream(source, options.chunk_size);
    json::Walker<Handler> walker(stream, grammar(), errors, options.build_model_geometry);
    walker.set_max_depth(options.max_depth);
    walker.set_number_runs(options.number_runs);
    walker.set_lenient(lenient);
    walker.run(stream);
    FileCheck out{
        DiagnosticSink(model_errors(&options.rules), options.max_diagnostics), {}, {}, {}, {}};
    out.facts.kind = FileKind::block_model;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.read_to_end = walker.read_to_end();
    ModelFacts& facts = out.facts.of.emplace<ModelFacts>(walker.handler().take_facts());
    out.model_geometry = walker.handler().take_geometry();
    Tally tally;
    std::vector<Diagnostic> found = take_in_file_order(errors, tally);
    if (facts.problem.empty() && !found.empty()) {
        facts.problem = found.front().message;
        facts.problem_span = found.front().span;
    }
    // What makes Minecraft refuse the model is the model's own finding, at its place; the
    // armature that needs the model is not blamed for it (M605 is for a model armlint cannot
    // read at all).
    for (Diagnostic& d : found) {
        DiagnosticBuilder kept = out.sink.diag(d.rule, d.span);
        if (!kept) continue;
        facts.problem_reported = true;
        d.severity = kept->severity;
        *kept = std::move(d);
    }
    return out;
}

}  // namespace armlint::model
