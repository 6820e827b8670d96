#include "cli/sample_stream.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <thread>
#include <vector>

#include "cli/terminal.hpp"
#include "core/write_all.hpp"

namespace armlint::cli {

namespace {

// Standard output written with write(2), SIGPIPE ignored: a closed pipe is EPIPE, a reader that
// went away, which ends the run quietly as `head` users expect (not a signal, not an error).
class StdoutOutput : public TextOutput {
  public:
    StdoutOutput() { std::signal(SIGPIPE, SIG_IGN); }
    bool write(std::string_view text) override { return write_all(STDOUT_FILENO, text); }
    // A pipe whose reader has gone polls as POLLERR on Linux, before anything is written.
    bool still_read() override {
        pollfd fd{STDOUT_FILENO, POLLOUT, 0};
        return ::poll(&fd, 1, 0) <= 0 || (fd.revents & POLLERR) == 0;
    }
};

// The clips' documents in clip order while `jobs` clips are evaluated at once. The first clip
// not yet finished (the head) writes straight through; the others gather their text until it
// is their turn, and wait once they hold kHeld bytes, so memory stays bounded by jobs * kHeld
// however long a clip is.
class OrderedOutput {
  public:
    OrderedOutput(TextOutput& out, std::size_t clips) : out_(out), held_(clips), done_(clips) {}

    bool write(std::size_t clip, std::string_view text) {
        std::unique_lock lock(mutex_);
        if (gone_) return false;
        if (clip != head_) {
            held_[clip] += text;
            turn_.wait(lock, [&] { return gone_ || clip == head_ || held_[clip].size() < kHeld; });
            return !gone_;
        }
        return pass_on(text);
    }

    bool still_read() {
        if (gone_.load() || out_.still_read()) return !gone_.load();
        // Under the lock, so that a clip about to wait for its turn sees it.
        std::lock_guard lock(mutex_);
        gone_ = true;
        turn_.notify_all();
        return false;
    }

    // The clip's document is complete: the next clips' held text goes out, in order.
    void finish(std::size_t clip) {
        std::unique_lock lock(mutex_);
        done_[clip] = true;
        while (head_ < done_.size() && done_[head_]) {
            ++head_;
            if (head_ < held_.size() && !gone_) {
                pass_on(held_[head_]);
                std::string().swap(held_[head_]);
            }
        }
        turn_.notify_all();
    }

    bool gone() const { return gone_.load(); }

  private:
    static constexpr std::size_t kHeld = 256 * 1024;

    bool pass_on(std::string_view text) {
        if (out_.write(text)) return true;
        gone_ = true;
        turn_.notify_all();
        return false;
    }

    TextOutput& out_;
    std::mutex mutex_;
    std::condition_variable turn_;
    std::vector<std::string> held_;  // per clip, what waits for its turn
    std::vector<char> done_;         // per clip, its document is complete
    std::size_t head_ = 0;
    std::atomic<bool> gone_ = false;
};

// One clip's side of the ordered output.
class ClipOutput : public TextOutput {
  public:
    ClipOutput(OrderedOutput& ordered, std::size_t clip) : ordered_(ordered), clip_(clip) {}
    bool write(std::string_view text) override { return ordered_.write(clip_, text); }
    bool still_read() override { return ordered_.still_read(); }

  private:
    OrderedOutput& ordered_;
    std::size_t clip_;
};

// Every evaluation that would throw (or hang) in Forge, as messages, as the times go by.
void collect_errors(const TimeSample& sample, std::set<std::string>& messages) {
    for (const JointSample& j : sample.joints) {
        if (j.error) messages.insert(j.error->message());
    }
    for (const ElementSample& e : sample.elements) {
        if (e.error) messages.insert(e.error->message());
    }
}

void collect_errors(const ClipSample& header, std::set<std::string>& messages) {
    if (header.error) messages.insert(header.error->message());
    for (const PollSample& p : header.polls) {
        if (p.error) messages.insert(p.error->message());
    }
}

}  // namespace

StreamResult stream_sample(const Armature& armature, const std::string& file,
                           const SampleRequest& request, SampleFormat format, unsigned jobs) {
    std::vector<std::string> clips = request.clips;
    if (clips.empty()) {
        for (const Clip& clip : armature.clips)
            clips.push_back(clip.name);
    }
    SampleReport header;
    header.file = file;
    header.with_matrix = request.with_matrix;
    header.with_elements = request.with_elements;
    header.with_events = !request.poll_windows.empty();
    header.table_width = terminal_width(STDOUT_FILENO);
    StdoutOutput out;
    std::string text;
    render_sample_begin(text, header, format);
    StreamResult result;
    if (!out.write(text)) return {{}, true};
    OrderedOutput ordered(out, clips.size());
    std::atomic<std::size_t> next_clip = 0;
    std::mutex errors_mutex;
    // Clips are independent: `jobs` threads take the next clip until none is left.
    auto work = [&] {
        std::set<std::string> errors;
        for (std::size_t k = next_clip++; k < clips.size(); k = next_clip++) {
            ClipStream stream = stream_clip(armature, clips[k], request);
            collect_errors(stream.header, errors);
            ClipStream watched{stream.header, [&](TimeParts parts, const TimeSampleSink& sink) {
                                   return stream.for_each_time(parts, [&](const TimeSample& s) {
                                       collect_errors(s, errors);
                                       return sink(s);
                                   });
                               }};
            ClipOutput clip_out(ordered, k);
            render_sample_clip(clip_out, watched, header, format, k == 0);
            ordered.finish(k);
        }
        std::lock_guard lock(errors_mutex);
        result.errors.merge(errors);
    };
    const unsigned threads_wanted = jobs == 0 ? std::thread::hardware_concurrency() : jobs;
    const std::size_t thread_count =
        std::max<std::size_t>(1, std::min<std::size_t>(threads_wanted, clips.size()));
    std::vector<std::thread> threads;
    for (std::size_t i = 1; i < thread_count; ++i)
        threads.emplace_back(work);
    work();
    for (std::thread& t : threads)
        t.join();
    text.clear();
    render_sample_end(text, format);
    result.reader_gone = ordered.gone() || !out.write(text);
    return result;
}

}  // namespace armlint::cli
