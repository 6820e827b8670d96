// One file, checked with its kind's grammar and handler (kinds/registry.hpp).
#include <algorithm>

#include "armlint/check.hpp"
#include "json/lenient.hpp"
#include "kinds/registry.hpp"
#include "kinds/sniff_kind.hpp"

namespace armlint {

// An armature or ASM that does not read as JSON may be in the lenient syntax Forge's Gson
// accepts (forge-behaviour.md, asm-behaviour.md): it is read again as Gson reads it, and checked
// to its end (or to the first thing Gson rejects too). A model keeps its strict reading: what
// Minecraft's model loader accepts is not measured.
FileCheck check_file(Source& source, FileKind kind, const CheckOptions& options) {
    const kinds::Kind& info = kinds::kind_info(kind);
    FileCheck strict = info.check(source, nullptr, options);
    if (strict.facts.syntax_ok || !info.lenient) return strict;
    const json::LenientReading lenient = json::read_lenient(source);
    if (!lenient.changes_anything()) return strict;
    json::PatchedSource patched(source, lenient);
    return info.check(patched, &lenient, options);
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

FileCheck check_source(Source& source, const CheckOptions& options) {
    // Judged as a file under armatures/ is: an ASM's content is checked as an ASM (S011) in one
    // walk, not first as a broken armature.
    const KindVerdict verdict = judge_kind(source, FileKind::armature, Placement::kind_folder);
    CheckOptions judged = options;
    judged.kept_in_other_folder = verdict.kept_in_other_folder;
    return check_file(source, verdict.kind.value_or(FileKind::armature), judged);
}

std::string_view file_kind_name(FileKind kind) {
    return kinds::kind_info(kind).name;
}

}  // namespace armlint
