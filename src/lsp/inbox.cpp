#include "lsp/inbox.hpp"

namespace armlint::lsp {

// Ids cancelled but never seen again are forgotten past this many.
constexpr std::size_t kMaxCancelled = 1024;

void Inbox::push(std::unique_ptr<Incoming> incoming) {
    {
        std::lock_guard lock(mutex_);
        queue_.push_back(std::move(incoming));
    }
    ready_.notify_one();
}

std::unique_ptr<Incoming> Inbox::pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [this] { return !queue_.empty(); });
    std::unique_ptr<Incoming> next = std::move(queue_.front());
    queue_.pop_front();
    return next;
}

void Inbox::cancel(const std::string& id_json) {
    std::lock_guard lock(mutex_);
    if (cancelled_.size() >= kMaxCancelled) cancelled_.clear();
    cancelled_.insert(id_json);
}

bool Inbox::take_cancelled(const std::string& id_json) {
    std::lock_guard lock(mutex_);
    return cancelled_.erase(id_json) > 0;
}

}  // namespace armlint::lsp
