#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace armlint::cli {

Progress::Progress() {
    const char* ci = std::getenv("CI");
    if (!isatty(STDERR_FILENO) || (ci != nullptr && *ci != '\0')) return;
    painter_ = std::thread([this] { paint(); });
}

Progress::~Progress() {
    if (!painter_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    stop_signal_.notify_all();
    painter_.join();
    if (painted_) std::fputs("\r\x1b[2K", stderr);
}

void Progress::paint() {
    using namespace std::chrono_literals;
    std::unique_lock<std::mutex> lock(mutex_);
    if (stop_signal_.wait_for(lock, 500ms, [this] { return stop_; })) return;
    while (!stop_) {
        const std::size_t total = total_.load(std::memory_order_relaxed);
        if (total > 0) {
            std::fprintf(stderr, "\r\x1b[2Karmlint: checked %zu of %zu files",
                         done_.load(std::memory_order_relaxed), total);
            std::fflush(stderr);
            painted_ = true;
        }
        stop_signal_.wait_for(lock, 100ms, [this] { return stop_; });
    }
}

}  // namespace armlint::cli
