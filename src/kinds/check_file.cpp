// One file, checked with its kind's grammar and handler.
#include <algorithm>

#include "armlint/armature_grammar.hpp"
#include "armlint/check.hpp"
#include "armlint/model_grammar.hpp"
#include "armlint/state_machine_grammar.hpp"
#include "json/chunked_stream.hpp"
#include "json/lenient.hpp"
#include "json/walker.hpp"
#include "kinds/armature/handler.hpp"
#include "kinds/model/handler.hpp"
#include "kinds/state_machine/handler.hpp"

namespace armlint {

namespace {

constexpr std::string_view kCheckedAsMachine =
    "this is an animation state machine, not an armature; it is checked as one";

// `found_in_armatures`: the file was checked as an armature first and turned out to be an ASM
// (rule S011 says so, as an info, at its first byte).
// `lenient`: the file is read through the patches of this lenient reading (json/lenient.hpp).
FileCheck check_state_machine(Source& source, const json::LenientReading* lenient,
                              const CheckOptions& options, std::optional<Span> found_in_armatures) {
    FileCheck out{DiagnosticSink(options.rules, options.max_diagnostics), {}, {}, {}};
    if (found_in_armatures) {
        if (auto d = out.sink.diag(RuleId::asm_file, *found_in_armatures))
            d.says("{}", kCheckedAsMachine);
    }
    json::ChunkedStream stream(source, options.chunk_size);
    machine::HandlerOptions handler_options{options.asm_parameters_declared,
                                            &options.asm_parameters};
    json::Walker<machine::Handler> walker(stream, machine::grammar(), out.sink, handler_options);
    walker.set_max_depth(options.max_depth);
    walker.set_lenient(lenient);
    walker.run(stream);
    if (options.kept_in_other_folder && !found_in_armatures && walker.syntax_ok()) {
        const std::size_t begin = walker.root_begin();
        if (auto d = out.sink.diag(RuleId::asm_file, Span::exact_range(begin, begin + 1))) {
            d.says("{}", kCheckedAsMachine);
        }
    }
    out.facts.kind = FileKind::state_machine;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.read_to_end = walker.read_to_end();
    out.facts.state_machine = walker.handler().take_facts();
    if (options.build_state_machine && walker.syntax_ok() && !out.sink.has_errors()) {
        out.state_machine = walker.handler().take_machine();
    }
    return out;
}

FileCheck check_armature(Source& source, const json::LenientReading* lenient,
                         const CheckOptions& options) {
    FileCheck out{DiagnosticSink(options.rules, options.max_diagnostics), {}, {}, {}};
    json::ChunkedStream stream(source, options.chunk_size);
    json::Walker<armature::Handler> walker(stream, armature::grammar(), out.sink,
                                           options.build_armature, options.forge);
    walker.set_max_depth(options.max_depth);
    walker.set_lenient(lenient);
    walker.run(stream);
    if (walker.handler().is_state_machine()) {
        // Read it again as what it is; its findings as an armature mean nothing.
        const std::size_t begin = walker.root_begin();
        return check_state_machine(source, lenient, options, Span::exact_range(begin, begin + 1));
    }
    out.facts.kind = FileKind::armature;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.read_to_end = walker.read_to_end();
    out.facts.armature = walker.handler().take_facts();
    if (options.kept_in_other_folder && walker.syntax_ok()) {
        const std::size_t begin = walker.root_begin();
        if (auto d = out.sink.diag(RuleId::armature_outside_armatures,
                                   Span::exact_range(begin, begin + 1))) {
            d.says(
                "this is an armature, kept outside `armatures/`; it is checked as one, but "
                "Forge never loads it from here");
        }
    }
    if (options.build_armature && walker.syntax_ok() && !walker.handler().is_state_machine()) {
        out.armature = walker.handler().take_model();
    }
    return out;
}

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

FileCheck check_model(Source& source, const json::LenientReading* lenient,
                      const CheckOptions& options) {
    DiagnosticSink errors(model_errors(), 1);
    json::ChunkedStream stream(source, options.chunk_size);
    json::Walker<model::Handler> walker(stream, model::grammar(), errors);
    walker.set_max_depth(options.max_depth);
    walker.set_lenient(lenient);
    walker.run(stream);
    FileCheck out{
        DiagnosticSink(model_errors(&options.rules), options.max_diagnostics), {}, {}, {}};
    out.facts.kind = FileKind::block_model;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.read_to_end = walker.read_to_end();
    out.facts.model = walker.handler().take_facts();
    Tally tally;
    std::vector<Diagnostic> found = take_in_file_order(errors, tally);
    if (out.facts.model.problem.empty() && !found.empty()) {
        out.facts.model.problem = found.front().message;
        out.facts.model.problem_span = found.front().span;
    }
    // What makes Minecraft refuse the model is the model's own finding, at its place; the
    // armature that needs the model is not blamed for it (M605 is for a model armlint cannot
    // read at all).
    for (Diagnostic& d : found) {
        DiagnosticBuilder kept = out.sink.diag(d.rule, d.span);
        if (!kept) continue;
        out.facts.model.problem_reported = true;
        d.severity = kept->severity;
        *kept = std::move(d);
    }
    return out;
}

FileCheck check_kind(Source& source, const json::LenientReading* lenient, FileKind kind,
                     const CheckOptions& options) {
    switch (kind) {
        case FileKind::block_model:
            return check_model(source, lenient, options);
        case FileKind::state_machine:
            return check_state_machine(source, lenient, options, std::nullopt);
        case FileKind::armature:
        default:
            return check_armature(source, lenient, options);
    }
}

}  // namespace

// An armature or ASM that does not read as JSON may be in the lenient syntax Forge's Gson
// accepts (forge-behaviour.md, asm-behaviour.md): it is read again as Gson reads it, and checked
// to its end (or to the first thing Gson rejects too). A model keeps its strict reading: what
// Minecraft's model loader accepts is not measured.
FileCheck check_file(Source& source, FileKind kind, const CheckOptions& options) {
    FileCheck strict = check_kind(source, nullptr, kind, options);
    if (strict.facts.syntax_ok || kind == FileKind::block_model) return strict;
    const json::LenientReading lenient = json::read_lenient(source);
    if (!lenient.changes_anything()) return strict;
    json::PatchedSource patched(source, lenient);
    return check_kind(patched, &lenient, kind, options);
}

std::vector<Diagnostic> take_in_file_order(DiagnosticSink& sink, Tally& tally) {
    std::vector<Diagnostic> diagnostics = sink.take_diagnostics(tally);
    // Deferred checks (end of clip, end of file) report late: restore file order.
    auto offset = [](const Diagnostic& d) {
        return d.span.start == SpanStart::exact ? d.span.begin : d.span.end;
    };
    std::stable_sort(
        diagnostics.begin(), diagnostics.end(),
        [&](const Diagnostic& a, const Diagnostic& b) { return offset(a) < offset(b); });
    return diagnostics;
}

CheckResult check_source(Source& source, const CheckOptions& options) {
    FileCheck file = check_file(source, FileKind::armature, options);
    CheckResult result;
    result.diagnostics = take_in_file_order(file.sink, result.tally);
    result.syntax_ok = file.facts.syntax_ok;
    result.armature = std::move(file.armature);
    result.facts = std::move(file.facts);
    return result;
}

std::string_view file_kind_name(FileKind kind) {
    switch (kind) {
        case FileKind::armature:
            return "armature";
        case FileKind::block_model:
            return "block model";
        case FileKind::state_machine:
            return "animation state machine";
    }
    return "file";
}

}  // namespace armlint
