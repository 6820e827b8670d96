#include "kinds/armature/check.hpp"

#include "armlint/armature_grammar.hpp"
#include "json/chunked_stream.hpp"
#include "json/walker.hpp"
#include "kinds/armature/handler.hpp"
#include "kinds/state_machine/check.hpp"

namespace armlint::armature {

FileCheck check(Source& source, const json::LenientReading* lenient, const CheckOptions& options) {
    FileCheck out{DiagnosticSink(options.rules, options.max_diagnostics), {}, {}, {}, {}};
    json::ChunkedStream stream(source, options.chunk_size);
    json::Walker<Handler> walker(stream, grammar(), out.sink, options.build_armature,
                                 options.forge);
    walker.set_max_depth(options.max_depth);
    walker.set_number_runs(options.number_runs);
    walker.set_lenient(lenient);
    walker.run(stream);
    if (walker.handler().is_state_machine()) {
        // Read it again as what it is; its findings as an armature mean nothing.
        const std::size_t begin = walker.root_begin();
        return machine::check_found_in_armatures(source, lenient, options,
                                                 Span::exact_range(begin, begin + 1));
    }
    out.facts.kind = FileKind::armature;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.read_to_end = walker.read_to_end();
    out.facts.of = walker.handler().take_facts();
    if (options.kept_in_other_folder && walker.syntax_ok()) {
        const std::size_t begin = walker.root_begin();
        if (auto d = out.sink.diag(RuleId::armature_outside_armatures,
                                   Span::exact_range(begin, begin + 1))) {
            d.says(
                "this is an armature, kept outside `armatures/`; it is checked as one, but "
                "Forge never loads it from here");
        }
    }
    if (options.build_armature && walker.syntax_ok()) out.armature = walker.handler().take_model();
    return out;
}

}  // namespace armlint::armature
