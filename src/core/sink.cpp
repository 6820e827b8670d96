#include "armlint/sink.hpp"

#include <algorithm>

namespace armlint {

namespace {
thread_local std::uint64_t messages_formatted = 0;

bool is_value_rule(RuleId rule) {
    return rule_info(rule).kind == RuleKind::value;
}
}  // namespace

void DiagnosticBuilder::set_message(std::string message) {
    ++messages_formatted;
    kept_->message = std::move(message);
}

std::uint64_t messages_formatted_on_this_thread() {
    return messages_formatted;
}

FileRules::FileRules() {
    on_.fill(true);
    for (const Rule& r : all_rules())
        severity_[index(r.id)] = r.severity;
}

void FileRules::set(RuleId rule, Severity severity) {
    on_[index(rule)] = true;
    severity_[index(rule)] = severity;
}

std::size_t Tally::of(Severity s) const {
    return s == Severity::error ? errors : s == Severity::warning ? warnings : infos;
}

std::size_t Tally::hidden() const {
    std::size_t n = 0;
    for (Severity s : {Severity::info, Severity::warning}) {
        if (s < lowest_shown) n += of(s);
    }
    return n;
}

DiagnosticSink::DiagnosticSink(FileRules rules, std::size_t cap)
    : rules_(std::move(rules)), cap_(cap), per_rule_(all_rules().size(), 0) {}

bool DiagnosticSink::full_for(Severity severity) const {
    if (severity == Severity::error) return kept_errors_ >= kErrorMemoryLimit;
    return kept_live_ - kept_errors_ >= cap_;
}

bool DiagnosticSink::admit(RuleId rule) {
    const std::optional<Severity> severity = rules_.severity(rule);
    if (!severity) return false;
    ++per_rule_[static_cast<std::size_t>(rule)];
    // Below --severity: only counted, in the same log as the capped ones, so that a later
    // duplicate key can still discard it.
    if (*severity >= rules_.lowest_shown() && !full_for(*severity)) return true;
    count_over_cap(rule);
    return false;
}

DiagnosticBuilder DiagnosticSink::diag(RuleId rule, Span span) {
    if (!admit(rule)) return DiagnosticBuilder();
    const Rule& r = rule_info(rule);
    Diagnostic& d = kept_.emplace_back();
    d.rule = rule;
    d.severity = *rules_.severity(rule);
    d.span = span;
    d.help = std::string(r.fix);
    d.note = std::string(r.forge);
    ++kept_live_;
    if (d.severity == Severity::error) ++kept_errors_;
    return DiagnosticBuilder(&d);
}

void DiagnosticSink::count_over_cap(RuleId rule) {
    ++counted_total_;
    if (!counted_.empty() && counted_.back().rule == rule && !counted_.back().discarded) {
        ++counted_.back().length;
        return;
    }
    counted_.push_back({rule, false, 1});
}

DiagnosticSink::Mark DiagnosticSink::mark() const {
    return {kept_.size(), counted_total_};
}

void DiagnosticSink::discard_values(Mark from, Mark to) {
    to.kept = std::min(to.kept, kept_.size());
    for (std::size_t i = from.kept; i < to.kept; ++i) {
        Diagnostic& d = kept_[i];
        if (d.discarded || !is_value_rule(d.rule)) continue;
        d.discarded = true;
        --kept_live_;
        if (d.severity == Severity::error) --kept_errors_;
        --per_rule_[static_cast<std::size_t>(d.rule)];
    }
    discard_counted(from.counted, std::min(to.counted, counted_total_));
}

// Marks the value diagnostics at log positions [from, to) as discarded, splitting runs at the
// range's ends. Discards are nearly always of recent diagnostics, so the walk starts at the end.
void DiagnosticSink::discard_counted(std::uint64_t from, std::uint64_t to) {
    if (from >= to) return;
    std::uint64_t run_end = counted_total_;
    for (std::size_t i = counted_.size(); i-- > 0 && run_end > from;) {
        const std::uint64_t run_begin = run_end - counted_[i].length;
        const std::uint64_t lo = std::max(run_begin, from), hi = std::min(run_end, to);
        run_end = run_begin;
        if (lo >= hi || counted_[i].discarded || !is_value_rule(counted_[i].rule)) continue;
        per_rule_[static_cast<std::size_t>(counted_[i].rule)] -= hi - lo;
        // Split the run into [run_begin, lo), [lo, hi) discarded, [hi, old end).
        const CountedRun run = counted_[i];
        const std::uint64_t before = lo - run_begin, after = run_begin + run.length - hi;
        std::vector<CountedRun> pieces;
        if (before > 0) pieces.push_back({run.rule, false, before});
        pieces.push_back({run.rule, true, hi - lo});
        if (after > 0) pieces.push_back({run.rule, false, after});
        counted_.erase(counted_.begin() + static_cast<std::ptrdiff_t>(i));
        counted_.insert(counted_.begin() + static_cast<std::ptrdiff_t>(i), pieces.begin(),
                        pieces.end());
    }
}

void DiagnosticSink::rewind(Mark to) {
    for (std::size_t i = to.kept; i < kept_.size(); ++i) {
        const Diagnostic& d = kept_[i];
        if (d.discarded) continue;
        --kept_live_;
        if (d.severity == Severity::error) --kept_errors_;
        --per_rule_[static_cast<std::size_t>(d.rule)];
    }
    kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(std::min(to.kept, kept_.size())),
                kept_.end());
    while (counted_total_ > to.counted) {
        CountedRun& run = counted_.back();
        const std::uint64_t dropped = std::min(run.length, counted_total_ - to.counted);
        if (!run.discarded) per_rule_[static_cast<std::size_t>(run.rule)] -= dropped;
        run.length -= dropped;
        counted_total_ -= dropped;
        if (run.length == 0) counted_.pop_back();
    }
}

bool DiagnosticSink::has_errors() const {
    for (const Rule& r : all_rules()) {
        if (per_rule_[static_cast<std::size_t>(r.id)] > 0 &&
            rules_.severity(r.id) == Severity::error) {
            return true;
        }
    }
    return false;
}

std::vector<Diagnostic>& DiagnosticSink::settled() {
    std::erase_if(kept_, [](const Diagnostic& d) { return d.discarded; });
    return kept_;
}

std::vector<Diagnostic> DiagnosticSink::take_diagnostics(Tally& tally) {
    tally = Tally{};
    tally.cap = cap_;
    for (const Rule& r : all_rules()) {
        const std::size_t n = per_rule_[static_cast<std::size_t>(r.id)];
        if (n == 0) continue;
        const Severity s = *rules_.severity(r.id);
        tally.by_rule.push_back({r.id, s, n});
        (s == Severity::error     ? tally.errors
         : s == Severity::warning ? tally.warnings
                                  : tally.infos) += n;
    }
    tally.lowest_shown = rules_.lowest_shown();
    std::erase_if(kept_, [](const Diagnostic& d) { return d.discarded; });
    tally.not_shown = tally.total() - tally.hidden() - kept_.size();
    return std::move(kept_);
}

}  // namespace armlint
