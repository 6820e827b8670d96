#include "lsp/check_worker.hpp"

#include <algorithm>

namespace armlint::lsp {

CheckWorker::CheckWorker(Job job) : job_(std::move(job)), thread_([this] { loop(); }) {}

CheckWorker::~CheckWorker() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        pending_.clear();
    }
    changed_.notify_all();
    thread_.join();
}

void CheckWorker::schedule(const std::string& uri) {
    {
        std::lock_guard lock(mutex_);
        if (std::find(pending_.begin(), pending_.end(), uri) != pending_.end()) return;
        pending_.push_back(uri);
    }
    changed_.notify_all();
}

void CheckWorker::wait_idle() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return stopping_ || (pending_.empty() && !running_); });
}

void CheckWorker::loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
        if (stopping_) return;
        const std::string uri = std::move(pending_.front());
        pending_.pop_front();
        running_ = true;
        lock.unlock();
        job_(uri);
        lock.lock();
        running_ = false;
        changed_.notify_all();
    }
}

}  // namespace armlint::lsp
