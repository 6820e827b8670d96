#include "support/lsp_pack.hpp"

#include <algorithm>
#include <tuple>

#include "lsp/uri.hpp"

namespace armlint::testing {

std::string model_with(int elements) {
    std::string list;
    for (int i = 0; i < elements; ++i)
        list += std::string(i ? ", " : "") + R"({"from": [0, 0, 0], "to": [1, 1, 1], "faces": {}})";
    return "{\"elements\": [" + list + "]}\n";
}

std::string uri(const std::string& path) {
    return lsp::uri_of_path(path);
}

bool has(const std::vector<std::string>& codes, const std::string& code) {
    return std::find(codes.begin(), codes.end(), code) != codes.end();
}

Message diagnostics_where(LspClient& client, const std::string& file_uri,
                          const std::function<bool(const std::vector<std::string>&)>& wanted) {
    return client.wait_for([&](const rapidjson::Document& m) {
        return m.HasMember("method") &&
               std::string_view(m["method"].GetString()) == "textDocument/publishDiagnostics" &&
               m["params"]["uri"].GetString() == file_uri && wanted(codes_of(m));
    });
}

const rapidjson::Value* diagnostic_with(const rapidjson::Document& publish, std::string_view code) {
    for (const auto& d : publish["params"]["diagnostics"].GetArray()) {
        if (d.HasMember("code") && d["code"].GetString() == code) return &d;
    }
    return nullptr;
}

std::string apply_edits(std::string text, const rapidjson::Value& edits) {
    auto offset = [&](const rapidjson::Value& p) {
        std::size_t at = 0;
        for (int line = 0; line < p["line"].GetInt(); ++line)
            at = text.find('\n', at) + 1;
        return at + p["character"].GetUint();
    };
    std::vector<std::tuple<std::size_t, std::size_t, std::string>> list;
    for (const auto& e : edits.GetArray()) {
        list.emplace_back(offset(e["range"]["start"]), offset(e["range"]["end"]),
                          e["newText"].GetString());
    }
    std::sort(list.rbegin(), list.rend());
    for (const auto& [begin, end, with] : list)
        text.replace(begin, end - begin, with);
    return text;
}

std::string code_action_params(const std::string& file_uri, int line, int character,
                               const std::string& only) {
    return R"({"textDocument": {"uri": )" + json_string(file_uri) +
           R"(}, "range": {"start": {"line": )" + std::to_string(line) + R"(, "character": )" +
           std::to_string(character) + R"(}, "end": {"line": )" + std::to_string(line) +
           R"(, "character": )" + std::to_string(character) +
           R"(}}, "context": {"diagnostics": [])" +
           (only.empty() ? "" : R"(, "only": [")" + only + R"("])") + "}}";
}

}  // namespace armlint::testing
