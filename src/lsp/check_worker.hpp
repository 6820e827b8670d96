// The one thread that checks documents, so that reading and answering never wait for a check.
// Work is by URI, not by version: a document edited again while its check is pending is checked
// once, at its newest text; one edited while it is being checked is checked again afterwards
// (and the job drops the older result, see Diagnostics).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace armlint::lsp {

class CheckWorker {
  public:
    using Job = std::function<void(const std::string& uri)>;
    explicit CheckWorker(Job job);
    ~CheckWorker();  // finishes the running check, drops the pending ones
    CheckWorker(const CheckWorker&) = delete;
    CheckWorker& operator=(const CheckWorker&) = delete;

    void schedule(const std::string& uri);
    // Blocks until nothing is pending or running (shutdown: every edit gets its verdict).
    void wait_idle();

  private:
    void loop();
    Job job_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::string> pending_;
    bool running_ = false;
    bool stopping_ = false;
    std::thread thread_;  // last: started once the rest is ready
};

}  // namespace armlint::lsp
