// "checked 812 of 2000 files" on standard error while a long run works: only on a terminal,
// only after half a second, never in CI (the CI variable set), and erased when done.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>

namespace armlint::cli {

class Progress {
  public:
    Progress();   // starts the painter when standard error is a terminal outside CI
    ~Progress();  // stops it and erases the line
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Thread-safe: called by the checking threads as files finish.
    void update(std::size_t done, std::size_t total) {
        done_.store(done, std::memory_order_relaxed);
        total_.store(total, std::memory_order_relaxed);
    }
    bool enabled() const { return painter_.joinable(); }

  private:
    void paint();
    std::atomic<std::size_t> done_{0};
    std::atomic<std::size_t> total_{0};
    std::mutex mutex_;
    std::condition_variable stop_signal_;
    bool stop_ = false;
    bool painted_ = false;
    std::thread painter_;
};

}  // namespace armlint::cli
