#include "json/key_set.hpp"

#include <algorithm>
#include <functional>

namespace armlint::json {

void KeySet::clear() {
    arena_.clear();
    entries_.clear();
    // Keep the table's memory, but not a big table for a small map after a big one.
    if (slots_.size() > 64) {
        slots_.assign(64, Slot{});
    } else {
        std::fill(slots_.begin(), slots_.end(), Slot{});
    }
}

std::pair<std::uint32_t, bool> KeySet::insert(std::string_view key) {
    if ((entries_.size() + 1) * 2 > slots_.size()) grow();
    const std::uint64_t hash = std::hash<std::string_view>{}(key);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
        Slot& slot = slots_[i];
        if (slot.entry == 0) {
            slot = {hash, arena_.size(), key.size(),
                    static_cast<std::uint32_t>(entries_.size() + 1)};
            arena_.append(key);
            entries_.emplace_back();
            return {slot.entry - 1, true};
        }
        if (slot.hash == hash && key_of(slot) == key) return {slot.entry - 1, false};
    }
}

void KeySet::grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 16 : old.size() * 2, Slot{});
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& slot : old) {
        if (slot.entry == 0) continue;
        std::size_t i = slot.hash & mask;
        while (slots_[i].entry != 0)
            i = (i + 1) & mask;
        slots_[i] = slot;
    }
}

}  // namespace armlint::json
