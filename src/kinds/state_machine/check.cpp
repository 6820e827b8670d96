#include "kinds/state_machine/check.hpp"

#include "json/chunked_stream.hpp"
#include "json/walker.hpp"
#include "kinds/state_machine/grammar.hpp"
#include "kinds/state_machine/handler.hpp"

namespace armlint::machine {

namespace {

constexpr const char* kNotAnArmature =
    "this is an animation state machine, not an armature; it is checked as one";

FileCheck check_machine(Source& source, const json::LenientReading* lenient,
                        const CheckOptions& options, std::optional<Span> found_in_armatures) {
    FileCheck out{DiagnosticSink(options.rules, options.max_diagnostics), {}, {}, {}, {}};
    if (found_in_armatures) {
        if (auto d = out.sink.diag(RuleId::asm_file, *found_in_armatures))
            d.says("{}", kNotAnArmature);
    }
    json::ChunkedStream stream(source, options.chunk_size);
    HandlerOptions handler_options{options.asm_parameters_declared, &options.asm_parameters};
    json::Walker<Handler> walker(stream, grammar(), out.sink, handler_options);
    walker.set_max_depth(options.max_depth);
    walker.set_number_runs(options.number_runs);
    walker.set_lenient(lenient);
    walker.run(stream);
    if (options.kept_in_other_folder && !found_in_armatures && walker.syntax_ok()) {
        const std::size_t begin = walker.root_begin();
        if (auto d = out.sink.diag(RuleId::asm_file, Span::exact_range(begin, begin + 1))) {
            d.says("{}", kNotAnArmature);
        }
    }
    out.facts.kind = FileKind::state_machine;
    out.facts.syntax_ok = walker.syntax_ok();
    out.facts.read_to_end = walker.read_to_end();
    out.facts.of = walker.handler().take_facts();
    if (options.build_state_machine && walker.syntax_ok() && !out.sink.has_errors()) {
        out.state_machine = walker.handler().take_machine();
    }
    return out;
}

}  // namespace

FileCheck check(Source& source, const json::LenientReading* lenient, const CheckOptions& options) {
    return check_machine(source, lenient, options, std::nullopt);
}

FileCheck check_found_in_armatures(Source& source, const json::LenientReading* lenient,
                                   const CheckOptions& options, Span first_byte) {
    return check_machine(source, lenient, options, first_byte);
}

}  // namespace armlint::machine
