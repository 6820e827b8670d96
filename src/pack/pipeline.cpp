#include "pack/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "armlint/check.hpp"
#include "core/parallel.hpp"
#include "core/source_manager.hpp"
#include "kinds/sniff_kind.hpp"
#include "pack/dependents.hpp"
#include "pack/model_rules.hpp"
#include "pack/pack_index.hpp"
#include "pack/pipeline_file.hpp"
#include "pack/state_machine_rules.hpp"

namespace armlint {

namespace {

// Notes the wall time since the previous lap under a phase's name.
class Stopwatch {
  public:
    explicit Stopwatch(std::vector<std::pair<const char*, double>>& laps) : laps_(laps) {}
    void lap(const char* phase) {
        const auto now = std::chrono::steady_clock::now();
        laps_.emplace_back(phase, std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

  private:
    std::vector<std::pair<const char*, double>>& laps_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

class Run {
  public:
    explicit Run(const RunOptions& options) : options_(options), index_(sources_) {}

    RunResult go() {
        RunResult result;
        Stopwatch clock(result.timings);
        sources_.set_max_member_size(options_.discovery.max_file_size);
        sources_.set_overlays(options_.overlays);
        result.discovery = discover(options_.paths, options_.stdin_name, options_.discovery,
                                    sources_, options_.stdin_bytes);
        for (const std::string& dir : options_.asset_folders)
            index_.add_asset_folder(dir);
        std::vector<TrackedFile*> batch;
        for (Input& input : result.discovery.inputs)
            batch.push_back(&add(std::move(input), true));
        result.discovery.inputs.clear();
        for (Input& model : result.discovery.models)
            index_.add(model.id, model.kind, model.path);
        result.discovery.models.clear();
        for (Input& file : result.discovery.context)
            index_.add(file.id, file.kind, file.path);
        result.discovery.context.clear();
        clock.lap("discovery");
        read_models_ahead(batch);
        clock.lap("models to read ahead");
        check_all(sources_, options_, batch);  // phase 1
        for (TrackedFile* c : batch)
            index_facts(*c);
        clock.lap("phase 1: the files");
        bring_dependents(batch);
        clock.lap("dependents");
        read_needed_models();  // phase 2: the cross-file rules, on facts only
        clock.lap("models the rules need");
        run_on_facts(Asked::model, [this](const pack::FactsOf& facts_of) {
            pack::check_models(index_, facts_of, sink_of());
        });
        run_on_facts(Asked::quietly, [this](const pack::FactsOf& facts_of) {
            pack::check_state_machines(index_, facts_of, sink_of());
        });
        clock.lap("phase 2: the pack rules");
        summary_.skipped = result.discovery.skipped;
        // Phase 3: each file's diagnostics placed and its report made, in parallel, in the
        // order of the files' ids.
        std::vector<TrackedFile*> reported, fixed_unreported;
        for (auto& [id, c] : checked_) {
            if (c->skipped) {
                summary_.skipped += c->input.named;
                continue;
            }
            if (c->quiet || c->speculative) continue;
            if (!c->reported && c->check && c->check->sink.kept_count() == 0) {
                // A model read for the pack rules, clean once fixed: its fixes still count.
                if (c->fixed) fixed_unreported.push_back(c.get());
                continue;
            }
            reported.push_back(c.get());
        }
        result.reports = finish_all(reported);
        result.fixed_unreported = finish_all(fixed_unreported);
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
        clock.lap("phase 3: placed and reported");
        return result;
    }

  private:
    std::vector<FileReport> finish_all(const std::vector<TrackedFile*>& files) {
        std::vector<FileReport> reports(files.size());
        parallel_for(
            files.size(), options_.jobs,
            [&](std::size_t i) { reports[i] = finish_file(sources_, options_, *files[i]); }, 16);
        return reports;
    }

    TrackedFile& add(Input input, bool reported) {
        auto c = std::make_unique<TrackedFile>();
        c->input = std::move(input);
        c->reported = reported;
        TrackedFile& ref = *c;
        checked_[ref.input.id] = std::move(c);
        return ref;
    }

    // A file of the index, to be read as `kind`.
    TrackedFile& track(const pack::PackEntry& e, FileKind kind, bool reported) {
        return add({e.id, kind, sources_.display(e.id), sources_.path(e.id)}, reported);
    }

    void index_facts(TrackedFile& c) {
        if (!c.check) return;
        const FileFacts& facts = c.check->facts;
        if (!c.quiet && !c.speculative) count(facts.kind);
        if (pack::PackEntry* e = index_.add(c.input.id, c.input.kind, c.input.path)) {
            e->facts = &facts;
            e->quiet = c.quiet;
        }
    }

    void count(FileKind kind) { ++summary_.read[static_cast<std::size_t>(kind)]; }

    // Phase 1 reads, beside each armature of a kind folder, the model of the same name: the
    // model rules will nearly always ask for it, and reading both in one parallel batch keeps
    // the cores busy where a second batch after the first would leave them waiting. (Not with
    // --fix: a model is fixed only when the rules ask for it.)
    void read_models_ahead(std::vector<TrackedFile*>& batch) {
        if (options_.fix) return;
        const std::size_t inputs = batch.size();
        for (std::size_t i = 0; i < inputs; ++i) {
            const Input& input = batch[i]->input;
            if (input.kind != FileKind::armature || input.placement != Placement::kind_folder) {
                continue;
            }
            pack::PackEntry* e = index_.add(input.id, input.kind, input.path);
            if (e == nullptr) continue;
            pack::PackEntry* m = index_.find(e->tree, "models", e->asset.location);
            if (m == nullptr || checked_.count(m->id)) continue;
            TrackedFile& c = track(*m, FileKind::block_model, false);
            c.speculative = true;
            batch.push_back(&c);
        }
    }

    // A model read ahead that the rules now ask for: from here on it is like one they read.
    bool claim(FileId id) {
        auto it = checked_.find(id);
        if (it == checked_.end() || !it->second->speculative) return false;
        it->second->speculative = false;
        if (it->second->check) count(it->second->check->facts.kind);
        return true;
    }

    // A named file brings its pack: the files whose verdict depends on it are checked and
    // reported with it (pack/dependents.hpp), the rest of the pack is read quietly, as needed.
    void bring_dependents(const std::vector<TrackedFile*>& batch) {
        std::vector<pack::PackEntry*> named;
        std::set<std::string> trees;
        for (TrackedFile* c : batch) {
            if (!c->input.named || !c->check) continue;
            if (pack::PackEntry* e = index_.entry(c->input.id)) {
                named.push_back(e);
                trees.insert(e->tree);
            }
        }
        if (named.empty()) return;
        const std::vector<std::string_view> folders = pack::dependent_folders(named);
        for (const std::string& tree : trees)
            index_.list_tree(tree, folders);
        answer_dependents_questions(named, trees);
        std::vector<TrackedFile*> dependents;
        for (pack::PackEntry* e :
             pack::dependents_of(index_, named, read_quietly(), is_state_machine())) {
            dependents.push_back(&promote(*e));
        }
        check_all(sources_, options_, dependents);
        for (TrackedFile* c : dependents)
            index_facts(*c);
    }

    // A file read quietly (or not yet) that is now reported: it is checked again, in full.
    TrackedFile& promote(pack::PackEntry& e, bool reported = true) {
        e.facts = nullptr;
        e.quiet = false;
        return track(e, e.kind, reported);
    }

    // dependents_of asks of each file of the named files' trees what it is: an ASM (judged from
    // its first keys), and, when a model is named, whether an armature's model chain reaches it
    // (the armature read quietly). Those questions are answered here first, in parallel; the
    // few ASMs found are read as they are asked for.
    void answer_dependents_questions(const std::vector<pack::PackEntry*>& named,
                                     const std::set<std::string>& trees) {
        const bool model_named = std::any_of(named.begin(), named.end(),
                                             [](auto* e) { return e->asset.folder == "models"; });
        std::vector<TrackedFile*> armatures;
        std::vector<pack::PackEntry*> unread;
        for (const std::string& tree : trees) {
            for (pack::PackEntry* e : index_.entries_in(tree)) {
                if (e->facts != nullptr || checked_.count(e->id) || e->asset.folder == "models") {
                    continue;
                }
                if (model_named && e->asset.folder == "armatures") {
                    TrackedFile& c = track(*e, e->kind, false);
                    c.quiet = true;
                    armatures.push_back(&c);
                } else {
                    unread.push_back(e);
                }
            }
        }
        check_all(sources_, options_, armatures);
        for (TrackedFile* c : armatures)
            index_facts(*c);
        std::vector<char> asm_content(unread.size(), 0);
        // A sniff is one small read: a thread pays for itself from a few dozen files on.
        parallel_for(
            unread.size(), options_.jobs,
            [&](std::size_t i) { asm_content[i] = holds_state_machine(*unread[i]); }, 32);
        for (std::size_t i = 0; i < unread.size(); ++i)
            sniffed_[unread[i]->id] = asm_content[i] != 0;
    }

    // Whether a file not read yet holds an ASM, from its first keys (kinds/sniff_kind.hpp).
    bool holds_state_machine(const pack::PackEntry& e) const {
        std::string error;
        std::unique_ptr<Source> source = sources_.open(e.id, error);
        if (!source) return true;  // read it, so that its problem is said where it belongs
        return judge_kind(*source, e.kind, Placement::kind_folder).kind == FileKind::state_machine;
    }

    // holds_state_machine, answered ahead for the files of the named files' trees.
    pack::IsStateMachine is_state_machine() {
        return [this](pack::PackEntry& e) {
            if (auto it = sniffed_.find(e.id); it != sniffed_.end()) return it->second;
            return holds_state_machine(e);
        };
    }

    // A file's facts for another file's question, reading it now, quietly, if it was not read.
    pack::FactsOf read_quietly() {
        return [this](pack::PackEntry& e) -> const FileFacts* {
            if (e.facts != nullptr) return e.facts;
            if (checked_.count(e.id)) return nullptr;  // read before, and unreadable
            TrackedFile& c = track(e, e.kind, false);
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
            std::vector<TrackedFile*> batch;
            std::vector<TrackedFile*> claimed;  // read ahead: their parents are wanted too
            for (pack::PackEntry* m : wanted) {
                if (m->quiet) {  // read for the dependents: now its findings count
                    batch.push_back(&promote(*m, false));
                    continue;
                }
                if (claim(m->id)) {
                    claimed.push_back(checked_[m->id].get());
                    continue;
                }
                if (m->facts != nullptr || checked_.count(m->id)) continue;
                batch.push_back(&track(*m, FileKind::block_model, false));
            }
            check_all(sources_, options_, batch);
            wanted.clear();
            for (TrackedFile* c : batch)
                index_facts(*c);
            batch.insert(batch.end(), claimed.begin(), claimed.end());
            for (TrackedFile* c : batch) {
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

    pack::SinkOf sink_of() {
        return [this](FileId id) -> DiagnosticSink& { return checked_[id]->check->sink; };
    }

    // How a file the cross-file rules ask for is read: a model, whose own findings count (it
    // is reported when it has any), or any file, quietly, for an ASM's question.
    enum class Asked { model, quietly };

    // The cross-file rules ask for files that may not have been read yet (the parent of a
    // model, the armature an ASM names). So they run over the facts already read, noting the
    // files they asked for in vain and whether they asked the disk for a folder or a path;
    // then those files are read, in parallel, the run's findings are taken back, and the
    // rules run again, until a run asks for nothing new. The run that stands did no I/O.
    void run_on_facts(Asked how, const std::function<void(const pack::FactsOf&)>& rules) {
        for (;;) {
            std::vector<std::pair<DiagnosticSink*, DiagnosticSink::Mark>> marks;
            for (auto& [id, c] : checked_) {
                if (c->check) marks.emplace_back(&c->check->sink, c->check->sink.mark());
            }
            std::vector<pack::PackEntry*> missing;
            std::vector<FileId> read_ahead;  // asked for, and read in phase 1 ahead of need
            std::set<FileId> asked;
            const std::size_t disk_reads = index_.disk_reads();
            rules([&](pack::PackEntry& e) -> const FileFacts* {
                if (e.facts != nullptr) {
                    if (how == Asked::model) read_ahead.push_back(e.id);
                    return e.facts;
                }
                // Read before and unreadable (nullptr), or to be read now.
                if (!checked_.count(e.id) && asked.insert(e.id).second) missing.push_back(&e);
                return nullptr;
            });
            if (missing.empty() && index_.disk_reads() == disk_reads) {
                for (FileId id : read_ahead)
                    claim(id);
                return;
            }
            for (auto& [sink, mark] : marks)
                sink->rewind(mark);
            std::vector<TrackedFile*> batch;
            for (pack::PackEntry* e : missing) {
                const FileKind kind = how == Asked::model ? FileKind::block_model : e->kind;
                TrackedFile& c = track(*e, kind, false);
                c.quiet = how == Asked::quietly;
                batch.push_back(&c);
            }
            check_all(sources_, options_, batch);
            for (TrackedFile* c : batch)
                index_facts(*c);
        }
    }

    const RunOptions& options_;
    SourceManager sources_;
    pack::PackIndex index_;
    std::map<FileId, std::unique_ptr<TrackedFile>> checked_;
    std::map<FileId, bool> sniffed_;  // files judged ASM or not from their first keys
    PackSummary summary_;
};

}  // namespace

RunResult run_check(const RunOptions& options) {
    return Run(options).go();
}

}  // namespace armlint
