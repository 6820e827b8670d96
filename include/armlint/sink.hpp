// The one way into a report. Every diagnostic a check makes is asked of a DiagnosticSink before
// any of it is built, and decided in this order: the policy (is the rule on for this file, at
// which severity), then the per-file cap (kept, or only counted). Only what is kept is then
// worded by its maker, and later placed at a line:column; a counted one costs a counter. Errors
// are never capped, so no error can be hidden by the warnings in front of it; every count a run
// prints (summary, exit status, --max-warnings, --statistics) includes what the cap did not keep.
#pragma once

#include <fmt/format.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "armlint/diagnostic.hpp"

namespace armlint {

// Errors are never capped; this only bounds memory on a pathological file (10^5 errors at about
// 300 bytes each). Errors past it are counted like capped warnings, and the run still fails.
inline constexpr std::size_t kErrorMemoryLimit = 100000;

// A diagnostic the sink keeps, handed back for its maker to fill in; empty when the sink turned it
// away or only counted it, and then its pointer and message are never built. It points into the
// sink: fill it in before the next diagnostic is asked for.
class DiagnosticBuilder {
  public:
    DiagnosticBuilder() = default;
    explicit DiagnosticBuilder(Diagnostic* kept) : kept_(kept) {}

    explicit operator bool() const { return kept_ != nullptr; }
    Diagnostic* operator->() const { return kept_; }
    Diagnostic& operator*() const { return *kept_; }

    // The JSON pointer of the value or key at fault.
    DiagnosticBuilder& at(std::string pointer) {
        kept_->pointer = std::move(pointer);
        return *this;
    }
    // The message, formatted here: the one place a diagnostic's words are made.
    template <typename... Args>
    DiagnosticBuilder& says(fmt::format_string<Args...> text, Args&&... args) {
        set_message(fmt::format(text, std::forward<Args>(args)...));
        return *this;
    }

  private:
    void set_message(std::string message);
    Diagnostic* kept_ = nullptr;
};

// How many messages DiagnosticBuilder::says has formatted on this thread: the tests check with it
// that a diagnostic the sink only counts costs no formatting.
std::uint64_t messages_formatted_on_this_thread();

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
    // In place, not on the heap: every file of a pack gets its own copy.
    std::array<bool, kRuleCount> on_;
    std::array<Severity, kRuleCount> severity_;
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

    // The policy's and the cap's decision on a diagnostic of `rule` at `span`, taken before any of
    // it is built: the diagnostic to fill in (kept at the policy's severity, with the rule
    // table's help and note), or an empty builder when the policy turns the rule off (it is not
    // counted) or its severity is below the shown ones or the cap is full for it (it is counted
    // here). Its maker builds the rest only when it is kept:
    //     if (auto d = sink.diag(rule, span)) d.at(pointer).says("...", ...);
    DiagnosticBuilder diag(RuleId rule, Span span);

    Mark mark() const;
    // Forge never binds a value that a later duplicate key replaces: its value diagnostics
    // (RuleKind::value) between the two marks are discarded and no longer counted.
    void discard_values(Mark from, Mark to);
    // Takes back every diagnostic kept or counted since `to`, as if they had never been made:
    // the cross-file rules run again when a run asked for a file not read yet.
    void rewind(Mark to);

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
    // Whether a diagnostic of `rule` is kept (true) or only counted or turned off (false).
    bool admit(RuleId rule);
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
