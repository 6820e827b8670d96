#include "lsp/session.hpp"

namespace armlint::lsp {

namespace {

bool is_valid_id(const Value& id) {
    return id.IsInt64() || id.IsString();
}

}  // namespace

Session::Session(const Hooks& hooks, Transport& transport)
    : hooks_(hooks),
      transport_(transport),
      worker_(std::make_unique<CheckWorker>(
          [this](const std::string& uri) { check_and_publish(uri); })) {}

bool Session::handle(const Value& message) {
    static const Value null_id;
    const Value* id = member(&message, "id");
    const auto version = string_at(&message, "jsonrpc");
    const auto method = string_at(&message, "method");
    if (!message.IsObject() || version != "2.0" || (id != nullptr && !is_valid_id(*id))) {
        transport_.reply_error(id != nullptr && is_valid_id(*id) ? *id : null_id,
                               ErrorCode::invalid_request,
                               "not a JSON-RPC 2.0 message (an object with \"jsonrpc\": \"2.0\", "
                               "a \"method\" and, for a request, an integer or string \"id\")");
        return true;
    }
    if (!method) {
        // A response to one of our requests (client/registerCapability): nothing to do. A
        // message with neither is invalid.
        if (id == nullptr || (!member(&message, "result") && !member(&message, "error"))) {
            transport_.reply_error(id ? *id : null_id, ErrorCode::invalid_request,
                                   "a message without \"method\"");
        }
        return true;
    }
    const Value* params = member(&message, "params");
    if (id != nullptr) {
        handle_request(*id, *method, params);
        return true;
    }
    if (*method == "exit") {
        worker_.reset();  // the running check ends; the pending ones are dropped
        return false;
    }
    handle_notification(*method, params);
    return true;
}

void Session::handle_request(const Value& id, std::string_view method, const Value* params) {
    if (method == "initialize") {
        if (initialized_) {
            transport_.reply_error(id, ErrorCode::invalid_request, "initialize came twice");
            return;
        }
        const Answer a = initialize(params);
        initialized_ = true;
        transport_.reply(id, a.result);
        return;
    }
    if (!initialized_) {
        transport_.reply_error(id, ErrorCode::server_not_initialized,
                               "the first request must be initialize");
        return;
    }
    if (shutdown_) {
        transport_.reply_error(id, ErrorCode::invalid_request,
                               "the server is shut down: only exit is accepted");
        return;
    }
    Answer answer = Answer::error(ErrorCode::method_not_found,
                                  "armlint does not implement " + std::string(method));
    if (method == "shutdown") {
        worker_->wait_idle();  // every edit so far gets its diagnostics
        shutdown_ = true;
        answer = {};
    } else if (method == "textDocument/codeAction") {
        answer = code_action(params);
    } else if (method == "textDocument/hover") {
        answer = hover(params);
    } else if (method == "textDocument/definition") {
        answer = definition(params);
    } else if (method == "textDocument/references") {
        answer = references(params);
    } else if (method == "textDocument/documentSymbol") {
        answer = document_symbol(params);
    } else if (method == "textDocument/completion") {
        answer = completion(params);
    }
    if (answer.failed) {
        transport_.reply_error(id, answer.code, answer.message);
    } else {
        transport_.reply(id, answer.result);
    }
}

void Session::handle_notification(std::string_view method, const Value* params) {
    // Before initialize, and after shutdown, notifications are dropped (exit aside).
    if (!initialized_ || shutdown_) return;
    if (method == "initialized") {
        initialized();
    } else if (method == "textDocument/didOpen") {
        did_open(params);
    } else if (method == "textDocument/didChange") {
        did_change(params);
    } else if (method == "textDocument/didSave") {
        did_save(params);
    } else if (method == "textDocument/didClose") {
        did_close(params);
    } else if (method == "workspace/didChangeWatchedFiles") {
        did_change_watched_files(params);
    }
    // Anything else ($/cancelRequest, $/setTrace, ...) needs nothing here: cancellation is
    // seen by the reading thread (server.cpp).
}

Answer Session::initialize(const Value* params) {
    const Value* watched =
        member(member(member(params, "capabilities"), "workspace"), "didChangeWatchedFiles");
    const Value* dynamic = member(watched, "dynamicRegistration");
    watch_registration_ = dynamic != nullptr && dynamic->IsBool() && dynamic->GetBool();
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("capabilities");
    w.StartObject();
    w.Key("positionEncoding");
    w.String("utf-16");
    w.Key("textDocumentSync");
    w.StartObject();
    w.Key("openClose");
    w.Bool(true);
    w.Key("change");
    w.Int(2);  // incremental
    w.Key("save");
    w.StartObject();
    w.Key("includeText");
    w.Bool(false);
    w.EndObject();
    w.EndObject();
    w.Key("hoverProvider");
    w.Bool(true);
    w.Key("definitionProvider");
    w.Bool(true);
    w.Key("referencesProvider");
    w.Bool(true);
    w.Key("documentSymbolProvider");
    w.Bool(true);
    w.Key("completionProvider");
    w.StartObject();
    w.Key("triggerCharacters");
    w.StartArray();
    for (const char* c : {"\"", "#", ":"})
        w.String(c);
    w.EndArray();
    w.EndObject();
    w.Key("codeActionProvider");
    w.StartObject();
    w.Key("codeActionKinds");
    w.StartArray();
    w.String("quickfix");
    w.String("source.fixAll.armlint");
    w.EndArray();
    w.EndObject();
    w.EndObject();
    w.Key("serverInfo");
    w.StartObject();
    w.Key("name");
    w.String("armlint");
    w.Key("version");
    write_string(w, hooks_.version);
    w.EndObject();
    w.EndObject();
    return Answer::of(std::string(buffer.GetString(), buffer.GetSize()));
}

void Session::initialized() {
    if (!watch_registration_) return;
    // Files of the pack change outside the editor (a model written by a tool): ask to be told.
    transport_.send(R"({"jsonrpc":"2.0","id":"armlint-watch","method":"client/registerCapability",)"
                    R"("params":{"registrations":[{"id":"armlint-watch",)"
                    R"("method":"workspace/didChangeWatchedFiles","registerOptions":{"watchers":[)"
                    R"({"globPattern":"**/*.json"},{"globPattern":"**/armlint.toml"},)"
                    R"({"globPattern":"**/.armlint.toml"}]}}]}})");
}

void Session::log(std::string_view message) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("type");
    w.Int(3);  // info
    w.Key("message");
    write_string(w, message);
    w.EndObject();
    transport_.notify("window/logMessage", {buffer.GetString(), buffer.GetSize()});
}

void Session::check_all_open() {
    for (const Document& d : documents_.all())
        worker_->schedule(d.uri);
}

}  // namespace armlint::lsp
