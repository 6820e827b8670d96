#include "fix/apply.hpp"

#include <algorithm>

namespace armlint::fix {

namespace {

struct Taken {
    std::size_t begin;
    std::size_t end;
    const Edit* edit;
};

// Two edits conflict when their ranges overlap, or when both insert at the same place (their
// order would be a guess). An insertion at the very end of a replaced range conflicts too.
bool conflicts(std::size_t b1, std::size_t e1, std::size_t b2, std::size_t e2) {
    if (b1 == e1 || b2 == e2) return b1 <= e2 && b2 <= e1;
    return b1 < e2 && b2 < e1;
}

}  // namespace

bool applies(const Diagnostic& d, bool unsafe) {
    if (!d.fix || d.fix->edits.empty()) return false;
    return d.fix->applicability == Applicability::safe || unsafe;
}

Applied apply_fixes(std::string_view text, const std::vector<Diagnostic>& diagnostics,
                    bool unsafe) {
    std::vector<const Diagnostic*> fixable;
    for (const Diagnostic& d : diagnostics) {
        if (applies(d, unsafe)) fixable.push_back(&d);
    }
    auto first_byte = [](const Diagnostic* d) {
        std::size_t b = SIZE_MAX;
        for (const Edit& e : d->fix->edits)
            b = std::min(b, e.span.begin);
        return b;
    };
    std::stable_sort(fixable.begin(), fixable.end(), [&](const Diagnostic* a, const Diagnostic* b) {
        return first_byte(a) < first_byte(b);
    });
    std::vector<Taken> taken;
    Applied out;
    for (const Diagnostic* d : fixable) {
        bool ok = true;
        for (const Edit& e : d->fix->edits) {
            if (e.span.begin > e.span.end || e.span.end > text.size()) ok = false;
            for (const Taken& t : taken) {
                if (ok && conflicts(e.span.begin, e.span.end, t.begin, t.end)) ok = false;
            }
        }
        for (std::size_t i = 0; ok && i < d->fix->edits.size(); ++i) {
            for (std::size_t j = i + 1; j < d->fix->edits.size(); ++j) {
                const Edit& a = d->fix->edits[i];
                const Edit& b = d->fix->edits[j];
                if (conflicts(a.span.begin, a.span.end, b.span.begin, b.span.end)) ok = false;
            }
        }
        if (!ok) continue;
        for (const Edit& e : d->fix->edits)
            taken.push_back({e.span.begin, e.span.end, &e});
        out.fixed.push_back(d->rule);
    }
    std::sort(taken.begin(), taken.end(), [](const Taken& a, const Taken& b) {
        return a.begin < b.begin || (a.begin == b.begin && a.end < b.end);
    });
    std::size_t at = 0;
    for (const Taken& t : taken) {
        out.text.append(text.substr(at, t.begin - at));
        out.text.append(t.edit->content);
        at = t.end;
    }
    out.text.append(text.substr(at));
    return out;
}

}  // namespace armlint::fix
