#include "lsp/server.hpp"

#include <rapidjson/error/en.h>
#include <unistd.h>

#include <thread>

#include "lsp/framing.hpp"
#include "lsp/inbox.hpp"
#include "lsp/session.hpp"

namespace armlint::lsp {

namespace {

// The reading thread: frames and JSON only, so that it keeps reading whatever is being checked
// or answered (a cancellation is seen while the requests before it wait).
void read_messages(int in_fd, int stop_fd, Inbox& inbox) {
    MessageReader reader(in_fd, kMaxMessageBytes, stop_fd);
    for (;;) {
        auto in = std::make_unique<Incoming>();
        const ReadStatus status = reader.next(in->body, in->error);
        if (status == ReadStatus::end) {
            in->kind = Incoming::Kind::end;
            inbox.push(std::move(in));
            return;
        }
        if (status == ReadStatus::bad_frame) {
            in->kind = Incoming::Kind::bad_frame;
            inbox.push(std::move(in));
            continue;
        }
        // Iterative: a hostile nesting depth cannot overflow the stack.
        in->json.ParseInsitu<rapidjson::kParseIterativeFlag>(in->body.data());
        if (in->json.HasParseError()) {
            in->kind = Incoming::Kind::bad_json;
            in->error = std::string("not JSON: ") +
                        rapidjson::GetParseError_En(in->json.GetParseError()) + " (at byte " +
                        std::to_string(in->json.GetErrorOffset()) + ")";
            in->body.clear();
            inbox.push(std::move(in));
            continue;
        }
        if (string_at(&in->json, "method") == "$/cancelRequest") {
            if (const Value* id = member(member(&in->json, "params"), "id")) {
                inbox.cancel(json_of(*id));
            }
        }
        inbox.push(std::move(in));
    }
}

bool cancelled(const Value& message, Inbox& inbox) {
    const Value* id = member(&message, "id");
    return id != nullptr && member(&message, "method") != nullptr &&
           inbox.take_cancelled(json_of(*id));
}

}  // namespace

int serve(int in_fd, int out_fd, const Hooks& hooks) {
    static const Value null_id;
    int stop[2];
    if (::pipe(stop) != 0) return 1;
    Transport transport(out_fd);
    Inbox inbox;
    std::thread reader(read_messages, in_fd, stop[0], std::ref(inbox));
    int status = 1;
    {
        Session session(hooks, transport);
        for (;;) {
            std::unique_ptr<Incoming> in = inbox.pop();
            if (in->kind == Incoming::Kind::end) {  // as if exit came
                status = session.exit_status();
                break;
            }
            if (in->kind != Incoming::Kind::message) {
                const bool frame = in->kind == Incoming::Kind::bad_frame;
                transport.reply_error(null_id,
                                      frame ? ErrorCode::invalid_request : ErrorCode::parse_error,
                                      (frame ? "unreadable message: " : "") + in->error);
                continue;
            }
            if (cancelled(in->json, inbox)) {
                transport.reply_error(in->json["id"], ErrorCode::request_cancelled,
                                      "cancelled by the client");
                continue;
            }
            if (!session.handle(in->json)) {
                status = session.exit_status();
                break;
            }
        }
    }
    const char wake = 1;
    (void)!::write(stop[1], &wake, 1);
    reader.join();
    ::close(stop[0]);
    ::close(stop[1]);
    return status;
}

}  // namespace armlint::lsp
