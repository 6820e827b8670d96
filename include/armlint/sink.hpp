// The one way into a report. Every diagnostic a check makes passes through a DiagnosticSink, in
// this order: the policy (is the rule on for this file, at which severity), then the per-file
// cap (kept, or only counted), and only what is kept is later placed at a line:column. Errors
// are never capped, so no error can be hidden by the warnings in front of it; every count a run
// prints (summary, exit status, --max-warnings, --statistics) includes what the cap did not keep.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint {

// Errors are never capped; this only bounds memory on a pathological file (10^5 errors at about
// 300 bytes each). Errors past it are counted like capped warnings, and the run still fails.
inline constexpr std::size_t kErrorMemoryLimit = 100000;

// What the policy says about every rule for one file: off, or on at a severity.
class FileRules {
  public:
    FileRules();  // every rule on, at its default severity
    std::optional<Severity> severity(RuleId rule) const {
        return on_[index(rule)] ? std::optional<Severity>(severity_[index(rule)]) : std::nullopt;
    }
    void turn_off(RuleId rule) { on_[index(rule)] = false; }
    void set(RuleId rule, Severity severity);  // turns it on too
    // --severity: diagnostics below `lowest` are counted but not kept.
    void show_from(Severity lowest) { lowest_shown_ = lowest; }
    Severity lowest_shown() const { return lowest_shown_; }

  private:
    static std::size_t index(RuleId rule) { return static_cast<std::size_t>(rule); }
    std::vector<bool> on_;
    std::vector<Severity> severity_;
    Severity lowest_shown_ = Severity::info;
};

class DiagnosticSink {
  public:
    // A position in the stream of diagnostics, for discarding what came after it.
    struct Mark {
        std::size_t kept = 0;
        std::uint64_t counted = 0;  // position in the log of diagnostics over the cap
    };

    explicit DiagnosticSink(FileRules rules = {}, std::size_t cap = kDefaultDiagnosticCap);

    // Whether a diagnostic of `rule` should be built and passed to keep(). False when the
    // policy turns the rule off (it is not counted), or when its severity is below the shown
    // ones or the cap is full for it (it is counted here). Call it before formatting a message, so
    // skipped ones cost nothing.
    bool admit(RuleId rule);
    // Keeps a diagnostic admit() let through, at the policy's severity.
    Diagnostic* keep(Diagnostic&& diagnostic);
    // admit() and keep() in one, for a diagnostic already built.
    Diagnostic* add(Diagnostic&& diagnostic);

    Mark mark() const;
    // Forge never binds a value that a later duplicate key replaces: its value diagnostics
    // (RuleKind::value) between the two marks are discarded and no longer counted.
    void discard_values(Mark from, Mark to);

    std::size_t kept_count() const { return kept_.size(); }
    Diagnostic& kept(std::size_t i) { return kept_[i]; }
    bool has_errors() const;

    // After the file's walk (no more discards): the kept diagnostics without the discarded ones,
    // to be placed at line:column in place while the file is still open. Diagnostics added
    // later (the pack rules) come after them.
    std::vector<Diagnostic>& settled();

    // The kept diagnostics (discarded ones removed, in the order kept) and the tally.
    std::vector<Diagnostic> take_diagnostics(Tally& tally);

  private:
    // Diagnostics counted but not kept (over the cap, or below the shown severity), run-length
    // encoded: a file of 10^7 quoted samples is one run.
    struct CountedRun {
        RuleId rule;
        bool discarded;
        std::uint64_t length;
    };
    void count_over_cap(RuleId rule);
    void discard_counted(std::uint64_t from, std::uint64_t to);
    bool full_for(Severity severity) const;

    FileRules rules_;
    std::size_t cap_;
    std::vector<Diagnostic> kept_;
    std::size_t kept_live_ = 0;    // kept and not discarded
    std::size_t kept_errors_ = 0;  // of those, errors
    std::vector<CountedRun> counted_;
    std::uint64_t counted_total_ = 0;
    std::vector<std::uint64_t> per_rule_;  // admitted and not discarded, by RuleId
};

}  // namespace armlint
