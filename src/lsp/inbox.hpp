// What the reading thread hands the dispatching thread: each message parsed (in place, so a
// large buffer is held once), or why a frame could not be read, or the end of the input.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "lsp/json.hpp"

namespace armlint::lsp {

struct Incoming {
    enum class Kind { message, bad_frame, bad_json, end } kind = Kind::message;
    std::string body;  // the parsed document points into it: never moved once parsed
    rapidjson::Document json;
    std::string error;
};

class Inbox {
  public:
    void push(std::unique_ptr<Incoming> incoming);
    std::unique_ptr<Incoming> pop();  // waits for the next one

    // $/cancelRequest is seen as soon as it is read, before the requests queued ahead of it.
    void cancel(const std::string& id_json);
    bool take_cancelled(const std::string& id_json);

  private:
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<std::unique_ptr<Incoming>> queue_;
    std::set<std::string> cancelled_;
};

}  // namespace armlint::lsp
