// One client's session: the lifecycle (initialize, shutdown, exit), the open documents, the
// checks and their verdicts, and a handler per method. Messages come in one at a time from the
// dispatching thread; diagnostics go out from the checking thread.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "lsp/check_worker.hpp"
#include "lsp/documents.hpp"
#include "lsp/file_texts.hpp"
#include "lsp/json.hpp"
#include "lsp/server.hpp"
#include "lsp/transport.hpp"
#include "lsp/verdicts.hpp"

namespace armlint::lsp {

// A request's answer: its result as JSON text, or an error.
struct Answer {
    std::string result = "null";
    bool failed = false;
    ErrorCode code = ErrorCode::internal_error;
    std::string message;

    static Answer of(std::string result) { return {std::move(result), false, {}, {}}; }
    static Answer error(ErrorCode code, std::string message) {
        return {"null", true, code, std::move(message)};
    }
    // A request about a place (hover, completion, ...) without its textDocument and position.
    static Answer without_position(std::string_view request) {
        return error(ErrorCode::invalid_params,
                     std::string(request) + " needs textDocument and position");
    }
};

class Session {
  public:
    Session(const Hooks& hooks, Transport& transport);

    // Handles one message that was read as JSON; false once `exit` came.
    bool handle(const Value& message);
    int exit_status() const { return shutdown_ ? 0 : 1; }

    // Requests.
    Answer initialize(const Value* params);
    Answer code_action(const Value* params);
    Answer hover(const Value* params);
    Answer definition(const Value* params);
    Answer references(const Value* params);
    Answer document_symbol(const Value* params);
    Answer completion(const Value* params);

    // Notifications.
    void did_open(const Value* params);
    void did_change(const Value* params);
    void did_save(const Value* params);
    void did_close(const Value* params);
    void did_change_watched_files(const Value* params);

  private:
    void handle_request(const Value& id, std::string_view method, const Value* params);
    void handle_notification(std::string_view method, const Value* params);
    void initialized();
    void check_all_open();
    void log(std::string_view message);  // window/logMessage

    // The checking thread's job: check `uri`, publish its diagnostics and its dependents'.
    void check_and_publish(const std::string& uri);
    // One report of that check published; its URI, or none when it is not (a jar's member,
    // another buffer edited since).
    std::optional<std::string> publish_report(const FileReport& report, const Document& root,
                                              const std::vector<Document>& open, FileTexts& texts);
    void publish(const std::string& uri, std::int64_t version, const std::string& diagnostics);
    void tell_configuration_problem(const std::string& problem);  // window/showMessage

    const Hooks& hooks_;
    Transport& transport_;
    Documents documents_;
    Verdicts verdicts_;
    // Held from "is this check still the newest?" to its diagnostics being sent, and while a
    // closed document's are cleared, so that no older verdict is sent after a newer one.
    std::mutex publish_mutex_;
    bool initialized_ = false;
    bool shutdown_ = false;
    bool watch_registration_ = false;      // the client registers file watchers we ask for
    std::string configuration_problem_;    // the last one shown (the checking thread's)
    std::unique_ptr<CheckWorker> worker_;  // last: its thread uses the members above
};

}  // namespace armlint::lsp
