#include "pack/pipeline_file.hpp"

#include <algorithm>
#include <atomic>
#include <tuple>

#include "core/parallel.hpp"
#include "fix/fix_loop.hpp"
#include "kinds/sniff_kind.hpp"

namespace armlint {

namespace {

CheckOptions check_options_for(const RunOptions& options, const Input& input) {
    CheckOptions check_options;
    if (options.rules_for) check_options.rules = options.rules_for(input);
    check_options.forge = options.forge;
    check_options.asm_parameters_declared = options.asm_parameters_declared;
    check_options.asm_parameters = options.asm_parameters;
    check_options.max_depth = options.max_depth;
    return check_options;
}

// The options that find a file's fixes: the fixable diagnostics past the first thousand, and
// those --severity only counts (it says what is shown, not what is fixed). The memory bound
// stays: a file with more findings than that gets the rest fixed in the next rounds.
CheckOptions fix_options_for(CheckOptions options) {
    options.max_diagnostics = kErrorMemoryLimit;
    options.rules.show_from(Severity::info);
    return options;
}

std::string read_all(Source& source) {
    std::string text;
    char chunk[1 << 16];
    for (std::size_t n; (n = source.read_at(text.size(), chunk, sizeof chunk)) > 0;)
        text.append(chunk, n);
    return text;
}

// --fix and --diff for one file: its fixes applied in memory, checking each round's result
// again with the file's own kind and policy, until nothing is left to apply. Nothing when the
// file has no fix.
std::optional<FixedFile> fix_file(Source& source, FileKind kind, const CheckOptions& options,
                                  bool unsafe) {
    const CheckOptions fix_options = fix_options_for(options);
    FileCheck first = check_file(source, kind, fix_options);
    Tally tally;
    std::vector<Diagnostic> found = first.sink.take_diagnostics(tally);
    if (!fix::has_fixes(found, unsafe)) return std::nullopt;
    FixedFile out;
    out.original = read_all(source);
    MemorySource original(source.name(), out.original);
    locate(original, found);
    auto recheck = [&](const std::string& bytes) {
        MemorySource fixed(source.name(), bytes);
        FileCheck check = check_file(fixed, kind, fix_options);
        std::vector<Diagnostic> again = std::move(check.sink.settled());
        if (!again.empty()) locate(fixed, again);
        return again;
    };
    fix::FixOutcome outcome =
        fix::fix_until_stable(out.original, std::move(found), unsafe, recheck);
    out.text = std::move(outcome.text);
    out.rules = std::move(outcome.fixed);
    return out;
}

}  // namespace

void check_one(const SourceManager& sources, const RunOptions& options, TrackedFile& c) {
    std::string error;
    std::unique_ptr<Source> source = sources.open(c.input.id, error);
    if (!source) {
        c.read_error = error;
        return;
    }
    CheckOptions check_options = check_options_for(options, c.input);
    if (c.quiet) {
        for (const Rule& r : all_rules())
            check_options.rules.turn_off(r.id);
    }
    // What the file is: what its folder says, unless its content says otherwise.
    KindVerdict verdict = judge_kind(*source, c.input.kind, c.input.placement);
    if (!verdict.kind) {
        c.skipped = true;
        return;
    }
    check_options.kept_in_other_folder = verdict.kept_in_other_folder;
    std::unique_ptr<MemorySource> fixed_source;
    if (options.fix && !c.quiet) {
        c.fixed = fix_file(*source, *verdict.kind, check_options, options.unsafe_fixes);
        if (std::string problem = source->read_problem(); !problem.empty()) {
            c.read_error = std::move(problem);
            return;
        }
        if (c.fixed && c.fixed->text != c.fixed->original) {
            if (sources.is_standard_input(c.input.id)) {
                c.fixed->applied = true;
            } else if (options.write_fixed && !sources.in_archive(c.input.id)) {
                c.fixed->applied =
                    options.write_fixed(sources.path(c.input.id), c.fixed->text, c.fixed->error);
            }
        }
        if (c.fixed && c.fixed->applied) {
            // What the file holds now is checked, and judged again (a fix can make a broken
            // file readable enough to tell what it is).
            fixed_source = std::make_unique<MemorySource>(source->name(), c.fixed->text);
            const KindVerdict again = judge_kind(*fixed_source, c.input.kind, c.input.placement);
            if (again.kind) verdict = again;
            check_options.kept_in_other_folder = verdict.kept_in_other_folder;
        }
    }
    if (c.input.placement != Placement::kind_folder) c.input.kind = *verdict.kind;
    Source& checked = fixed_source ? *fixed_source : *source;
    FileCheck check = check_file(checked, *verdict.kind, check_options);
    if (std::string problem = source->read_problem(); !problem.empty()) {
        c.read_error = std::move(problem);
        return;
    }
    c.check = std::make_unique<FileCheck>(std::move(check));
    if (!fixed_source && !c.quiet && c.check->sink.kept_count() > 0) {
        c.bytes = source->release_bytes();
    }
}

void check_all(const SourceManager& sources, const RunOptions& options,
               std::vector<TrackedFile*>& files) {
    std::atomic<std::size_t> done{0};
    // Two files a thread at least: a one-file run's armature and its model stay on one.
    parallel_for(
        files.size(), options.jobs,
        [&](std::size_t i) {
            check_one(sources, options, *files[i]);
            const std::size_t n = ++done;
            if (options.progress) options.progress(n, files.size());
        },
        2);
}

FileReport finish_file(const SourceManager& sources, const RunOptions& options, TrackedFile& c) {
    const Severity lowest_shown = options.lowest_shown;
    FileReport report;
    report.path = c.input.display;
    report.tally.lowest_shown = lowest_shown;
    if (!c.check) {
        report.unreadable = true;
        report.read_error = c.read_error;
        return report;
    }
    report.read_to_end = c.check->facts.read_to_end;
    std::vector<Diagnostic> all = c.check->sink.take_diagnostics(report.tally);
    if (!all.empty()) {
        // The bytes the diagnostics were found in: the fixed text, when the fix was applied.
        std::string error;
        std::unique_ptr<Source> source;
        if (c.fixed && c.fixed->applied) {
            source = std::make_unique<MemorySource>(c.input.display, c.fixed->text);
        } else if (c.bytes) {
            source = std::make_unique<MemorySource>(c.input.display, std::move(*c.bytes));
        } else {
            source = sources.open(c.input.id, error);
        }
        if (source) locate(*source, all);
    }
    c.bytes.reset();
    locate_related(sources, all);
    std::stable_sort(all.begin(), all.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::tie(a.location.start.line, a.location.start.column) <
               std::tie(b.location.start.line, b.location.start.column);
    });
    report.diagnostics = std::move(all);
    if (sources.in_archive(c.input.id)) {
        report.origin = FileReport::Origin::archive_member;
    } else if (sources.is_standard_input(c.input.id)) {
        report.origin = FileReport::Origin::standard_input;
    } else {
        report.file_path = sources.path(c.input.id);
    }
    if (c.fixed) {
        report.original_text = std::move(c.fixed->original);
        report.fixed_text = std::move(c.fixed->text);
        report.fixed = std::move(c.fixed->rules);
        report.fix_applied = c.fixed->applied;
        report.fix_error = std::move(c.fixed->error);
    }
    return report;
}

}  // namespace armlint
