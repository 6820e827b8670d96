#include "lsp/transport.hpp"

#include "core/write_all.hpp"
#include "lsp/framing.hpp"

namespace armlint::lsp {

std::string json_of(const Value& v) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    v.Accept(w);
    return {buffer.GetString(), buffer.GetSize()};
}

void Transport::send(const std::string& body) {
    const std::string message = frame(body);
    std::lock_guard lock(mutex_);
    if (!broken_ && !write_all(fd_, message)) broken_ = true;
}

void Transport::reply(const Value& id, const std::string& result) {
    send(R"({"jsonrpc":"2.0","id":)" + json_of(id) + R"(,"result":)" + result + "}");
}

void Transport::reply_error(const Value& id, ErrorCode code, std::string_view message) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("jsonrpc");
    w.String("2.0");
    w.Key("id");
    id.Accept(w);
    w.Key("error");
    w.StartObject();
    w.Key("code");
    w.Int(static_cast<int>(code));
    w.Key("message");
    write_string(w, message);
    w.EndObject();
    w.EndObject();
    send({buffer.GetString(), buffer.GetSize()});
}

void Transport::notify(std::string_view method, const std::string& params) {
    rapidjson::StringBuffer buffer;
    JsonWriter w(buffer);
    w.StartObject();
    w.Key("jsonrpc");
    w.String("2.0");
    w.Key("method");
    write_string(w, method);
    w.EndObject();
    std::string body(buffer.GetString(), buffer.GetSize());
    body.pop_back();  // the closing brace: the params go in raw
    send(body + R"(,"params":)" + params + "}");
}

}  // namespace armlint::lsp
