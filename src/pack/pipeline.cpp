#include "pack/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <memory>
#include <set>

#include "armlint/check.hpp"
#include "armlint/source_manager.hpp"
#include "core/parallel.hpp"
#include "fix/fix_loop.hpp"
#include "kinds/sniff_kind.hpp"
#include "pack/dependents.hpp"
#include "pack/model_rules.hpp"
#include "pack/pack_index.hpp"
#include "pack/state_machine_rules.hpp"

namespace armlint {

namespace {

// --fix and --diff: a file's bytes, what its fixes make of them, and whether the fixed text is
// what the file now holds (written, or standard input, whose fixed text the CLI prints).
struct FixedFile {
    std::string original;
    std::string text;
    std::vector<RuleId> rules;
    bool applied = false;
    std::string error;  // why it could not be written
};

// One file's check, kept from phase 1 to phase 3.
struct Checked {
    Input input;
    std::unique_ptr<FileCheck> check;  // nullptr: unreadable
    std::string read_error;
    bool reported = true;  // models only when phase 2 reports something on them
    bool quiet = false;    // read for another file's rules: its own findings are not wanted
    bool skipped = false;  // a named file that is no armature, ASM or model
    std::optional<FixedFile> fixed;
};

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

// Reads and checks one file (its diagnostics are placed at the end, in finish()). With --fix,
// the file is fixed first and what is checked is what the fix leaves.
void check_one(const SourceManager& sources, const RunOptions& options, Checked& c) {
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
}

void check_all(const SourceManager& sources, const RunOptions& options,
               std::vector<Checked*>& files) {
    std::atomic<std::size_t> done{0};
    parallel_for(files.size(), options.jobs, [&](std::size_t i) {
        check_one(sources, options, *files[i]);
        const std::size_t n = ++done;
        if (options.progress) options.progress(n, files.size());
    });
}

// Phase 3 for one file: its report, with every diagnostic the sink kept (phase 1's and phase
// 2's) placed at its line and column in one read of the file.
FileReport finish(const SourceManager& sources, const RunOptions& options, Checked& c) {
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
        std::unique_ptr<Source> source =
            c.fixed && c.fixed->applied
                ? std::make_unique<MemorySource>(c.input.display, c.fixed->text)
                : sources.open(c.input.id, error);
        if (source) locate(*source, all);
    }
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

class Run {
  public:
    explicit Run(const RunOptions& options) : options_(options), index_(sources_) {}

    RunResult go() {
        sources_.set_max_member_size(options_.discovery.max_file_size);
        sources_.set_overlays(options_.overlays);
        RunResult result;
        result.discovery = discover(options_.paths, options_.stdin_name, options_.discovery,
                                    sources_, options_.stdin_bytes);
        for (const std::string& dir : options_.asset_folders)
            index_.add_asset_folder(dir);
        std::vector<Checked*> batch;
        for (Input& input : result.discovery.inputs)
            batch.push_back(&add(std::move(input), true));
        result.discovery.inputs.clear();
        for (Input& model : result.discovery.models)
            index_.add(model.id, model.kind, model.path);
        result.discovery.models.clear();
        for (Input& file : result.discovery.context)
            index_.add(file.id, file.kind, file.path);
        result.discovery.context.clear();
        check_all(sources_, options_, batch);  // phase 1
        for (Checked* c : batch)
            index_facts(*c);
        bring_dependents(batch);
        read_needed_models();  // phase 2
        const pack::SinkOf sink_of = [&](FileId id) -> DiagnosticSink& {
            return checked_[id]->check->sink;
        };
        pack::check_models(index_, read_model(), sink_of);
        pack::check_state_machines(index_, read_file(), sink_of);
        summary_.skipped = result.discovery.skipped;
        for (auto& [id, c] : checked_) {  // phase 3
            if (c->skipped) {
                summary_.skipped += c->input.named;
                continue;
            }
            if (c->quiet) continue;
            if (!c->reported && c->check && c->check->sink.kept_count() == 0) {
                // A model read for the pack rules, clean once fixed: its fixes still count.
                if (c->fixed) result.fixed_unreported.push_back(finish(sources_, options_, *c));
                continue;
            }
            result.reports.push_back(finish(sources_, options_, *c));
        }
        for (const Unreadable& u : result.discovery.unreadable) {
            FileReport r;
            r.path = u.display;
            r.unreadable = true;
            r.unreadable_folder = u.folder;
            r.read_error = u.reason;
            r.tally.lowest_shown = options_.lowest_shown;
            result.reports.push_back(std::move(r));
        }
        std::stable_sort(result.reports.begin(), result.reports.end(),
                         [](const FileReport& a, const FileReport& b) { return a.path < b.path; });
        result.pack = summary_;
        result.pack.archives = result.discovery.archives;
        return result;
    }

  private:
    Checked& add(Input input, bool reported) {
        auto c = std::make_unique<Checked>();
        c->input = std::move(input);
        c->reported = reported;
        Checked& ref = *c;
        checked_[ref.input.id] = std::move(c);
        return ref;
    }

    void index_facts(Checked& c) {
        if (!c.check) return;
        const FileFacts& facts = c.check->facts;
        if (!c.quiet) count(facts.kind);
        if (pack::PackEntry* e = index_.add(c.input.id, c.input.kind, c.input.path)) {
            e->facts = &facts;
            e->quiet = c.quiet;
        }
    }

    void count(FileKind kind) { ++summary_.read[static_cast<std::size_t>(kind)]; }

    // A named file brings its pack: the files whose verdict depends on it are checked and
    // reported with it (pack/dependents.hpp), the rest of the pack is read quietly, as needed.
    void bring_dependents(const std::vector<Checked*>& batch) {
        std::vector<pack::PackEntry*> named;
        std::set<std::string> trees;
        for (Checked* c : batch) {
            if (!c->input.named || !c->check) continue;
            if (pack::PackEntry* e = index_.entry(c->input.id)) {
                named.push_back(e);
                trees.insert(e->tree);
            }
        }
        if (named.empty()) return;
        for (const std::string& tree : trees)
            index_.list_tree(tree);
        std::vector<Checked*> dependents;
        for (pack::PackEntry* e :
             pack::dependents_of(index_, named, read_quietly(), is_state_machine())) {
            dependents.push_back(&promote(*e));
        }
        check_all(sources_, options_, dependents);
        for (Checked* c : dependents)
            index_facts(*c);
    }

    // A file read quietly (or not yet) that is now reported: it is checked again, in full.
    Checked& promote(pack::PackEntry& e, bool reported = true) {
        e.facts = nullptr;
        e.quiet = false;
        return add({e.id, e.kind, sources_.display(e.id), sources_.path(e.id),
                    Placement::kind_folder, false},
                   reported);
    }

    // Whether a file not read yet holds an ASM, from its first keys (kinds/sniff_kind.hpp).
    pack::IsStateMachine is_state_machine() {
        return [this](pack::PackEntry& e) {
            std::string error;
            std::unique_ptr<Source> source = sources_.open(e.id, error);
            if (!source) return true;  // read it, so that its problem is said where it belongs
            return judge_kind(*source, e.kind, Placement::kind_folder).kind ==
                   FileKind::state_machine;
        };
    }

    // A file's facts for another file's question, reading it now, quietly, if it was not read.
    pack::ReadFile read_quietly() {
        return [this](pack::PackEntry& e) -> const FileFacts* {
            if (e.facts != nullptr) return e.facts;
            if (checked_.count(e.id)) return nullptr;  // read before, and unreadable
            Checked& c = add({e.id, e.kind, sources_.display(e.id), sources_.path(e.id),
                              Placement::kind_folder, false},
                             false);
            c.quiet = true;
            check_one(sources_, options_, c);
            index_facts(c);
            return e.facts;
        };
    }

    // The models the armatures need, read before the rules run: each armature's model, then
    // the parents of those that inherit their elements, a generation at a time in parallel.
    void read_needed_models() {
        std::vector<pack::PackEntry*> wanted;
        for (pack::PackEntry* a : index_.entries_of(FileKind::armature)) {
            if (a->facts == nullptr || a->facts->kind != FileKind::armature || a->quiet) continue;
            if (pack::PackEntry* m = index_.find(a->tree, "models", a->asset.location)) {
                ++summary_.matched;
                wanted.push_back(m);
            }
        }
        for (int generation = 0; !wanted.empty() && generation < 64; ++generation) {
            std::vector<Checked*> batch;
            for (pack::PackEntry* m : wanted) {
                if (m->quiet) {  // read for the dependents: now its findings count
                    batch.push_back(&promote(*m, false));
                    continue;
                }
                if (m->facts != nullptr || checked_.count(m->id)) continue;
                batch.push_back(&add(
                    {m->id, FileKind::block_model, sources_.display(m->id), sources_.path(m->id)},
                    false));
            }
            check_all(sources_, options_, batch);
            wanted.clear();
            for (Checked* c : batch) {
                index_facts(*c);
                pack::PackEntry* m = index_.entry(c->input.id);
                if (!c->check || m == nullptr) continue;
                const ModelFacts& facts = c->check->facts.model();
                if (!facts.problem.empty() || (facts.has_elements && facts.element_count > 0)) {
                    continue;
                }
                if (pack::PackEntry* p = pack::parent_of(index_, *m, c->check->facts)) {
                    wanted.push_back(p);
                }
            }
        }
    }

    // A model's facts for the rules, reading it now if the batches above did not.
    pack::ReadModel read_model() {
        return [this](pack::PackEntry& m) -> const FileFacts* {
            if (m.facts != nullptr) return m.facts;
            if (checked_.count(m.id)) return nullptr;  // read before, and unreadable
            Checked& c = add(
                {m.id, FileKind::block_model, sources_.display(m.id), sources_.path(m.id)}, false);
            check_one(sources_, options_, c);
            index_facts(c);
            return m.facts;
        };
    }

    // Any file's facts for the ASM rules (an armature a `<model>@<clip>` names), reading it now,
    // quietly, if it was not checked.
    pack::ReadFile read_file() {
        return [this](pack::PackEntry& e) -> const FileFacts* {
            if (e.facts != nullptr) return e.facts;
            if (checked_.count(e.id)) return nullptr;
            Checked& c = add({e.id, e.kind, sources_.display(e.id), sources_.path(e.id)}, false);
            c.quiet = true;
            check_one(sources_, options_, c);
            index_facts(c);
            return e.facts;
        };
    }

    const RunOptions& options_;
    SourceManager sources_;
    pack::PackIndex index_;
    std::map<FileId, std::unique_ptr<Checked>> checked_;
    PackSummary summary_;
};

}  // namespace

RunResult run_check(const RunOptions& options) {
    return Run(options).go();
}

}  // namespace armlint
