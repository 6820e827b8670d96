// One file, checked with its kind's grammar and handler.
#include <algorithm>

#include "armlint/armature_grammar.hpp"
#include "armlint/check.hpp"
#include "json/chunked_stream.hpp"
#include "json/walker.hpp"
#include "kinds/armature/handler.hpp"

namespace armlint {

namespace {

FileCheck check_armature(Source& source, const CheckOptions& options) {
    FileCheck out{DiagnosticSink(options.rules, options.max_diagnostics), {}, {}};
    json::ChunkedStream stream(source, options.chunk_size);
    json::Walker<armature::Handler> walker(stream, armature::grammar(), out.sink,
                                           options.build_armature);
    walker.run(stream);
    out.facts.kind = FileKind::armature;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.armature = walker.handler().take_facts();
    if (options.build_armature && walker.syntax_ok() && !walker.handler().is_state_machine()) {
        out.armature = walker.handler().take_model();
    }
    return out;
}

}  // namespace

FileCheck check_file(Source& source, FileKind kind, const CheckOptions& options) {
    switch (kind) {
        case FileKind::armature:
        default:
            return check_armature(source, options);
    }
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
