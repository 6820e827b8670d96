#include "lsp_latency.hpp"

#include <fmt/format.h>
#include <rapidjson/document.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "core/write_all.hpp"
#include "lsp/framing.hpp"
#include "measure.hpp"
#include "report/escape.hpp"

namespace armlint::bench {

namespace {

struct Pack {
    std::string armature, text;
    std::size_t sample_line = 0;  // a line holding one sample, `        1,`
};

// A clean armature of at least 1,000 lines (one sample a line), its model, and an ASM.
Pack write_pack(const std::string& root) {
    namespace fs = std::filesystem;
    const std::string base = root + "/assets/bench/";
    for (const char* folder : {"armatures/block", "models/block", "asms/block"})
        fs::create_directories(base + folder);
    std::string text = "{\n  \"joints\": {\n";
    constexpr int kJoints = 10, kSamples = 96;
    for (int j = 0; j < kJoints; ++j)
        text += fmt::format("    \"j{}\": {{\"{}\": [1.0]}}{}\n", j, j, j + 1 < kJoints ? "," : "");
    text +=
        "  },\n  \"clips\": {\n    \"spin\": {\n      \"loop\": true,\n      \"joint_clips\": {\n";
    Pack pack;
    for (int j = 0; j < kJoints; ++j) {
        text += fmt::format(
            "        \"j{}\": [{{\"variable\": \"offset_y\", \"type\": \"uniform\", "
            "\"interpolation\": \"linear\", \"samples\": [\n",
            j);
        for (int s = 0; s < kSamples; ++s) {
            if (j == 0 && s == 0)
                pack.sample_line =
                    static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
            text += fmt::format("          0.{}{}\n", s % 10, s + 1 < kSamples ? "," : "");
        }
        text += fmt::format("        ]}}]{}\n", j + 1 < kJoints ? "," : "");
    }
    text += "      },\n      \"events\": {}\n    }\n  }\n}\n";
    pack.armature = base + "armatures/block/big.json";
    pack.text = text;
    std::ofstream(pack.armature) << text;
    std::string elements;
    for (int j = 0; j < kJoints; ++j)
        elements += fmt::format("{}{{\"from\": [0, 0, 0], \"to\": [1, 1, 1], \"faces\": {{}}}}",
                                j ? ", " : "");
    std::ofstream(base + "models/block/big.json") << "{\"elements\": [" << elements << "]}\n";
    std::ofstream(base + "asms/block/big.json")
        << R"({"parameters": {}, "clips": {"spin": "bench:block/big@spin"}, "states": ["spin"],)"
        << R"( "transitions": {}, "start_state": "spin"})"
        << "\n";
    return pack;
}

// A minimal client: `armlint lsp` on two pipes.
class Server {
  public:
    explicit Server(const std::string& armlint) {
        int in[2], out[2];
        if (pipe(in) != 0 || pipe(out) != 0) std::exit(1);
        pid_ = fork();
        if (pid_ == 0) {
            dup2(in[0], 0), dup2(out[1], 1);
            for (int fd : {in[0], in[1], out[0], out[1]})
                close(fd);
            execl(armlint.c_str(), armlint.c_str(), "lsp", static_cast<char*>(nullptr));
            _exit(127);
        }
        close(in[0]), close(out[1]);
        to_ = in[1], from_ = out[0];
    }
    ~Server() {
        send(R"({"jsonrpc":"2.0","method":"exit"})");
        close(to_), close(from_);
        waitpid(pid_, nullptr, 0);
    }
    void send(const std::string& body) { write_all(to_, lsp::frame(body)); }
    // Reads until a publishDiagnostics for `uri` with `version`; false if the server ended.
    bool wait_for(const std::string& uri, long version) {
        for (;;) {
            while (const auto body = next_message()) {
                rapidjson::Document d;
                d.Parse(body->c_str());
                if (d.HasParseError() || !d.HasMember("params") || !d["params"].IsObject())
                    continue;
                const auto& p = d["params"];
                if (p.HasMember("uri") && p["uri"].GetString() == uri && p.HasMember("version") &&
                    p["version"].GetInt64() == version) {
                    return true;
                }
            }
            char chunk[1 << 16];
            const ssize_t n = read(from_, chunk, sizeof chunk);
            if (n <= 0) return false;
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }

  private:
    std::optional<std::string> next_message() {
        const std::size_t end = buffer_.find("\r\n\r\n");
        if (end == std::string::npos) return std::nullopt;
        const std::size_t length =
            std::strtoull(buffer_.c_str() + buffer_.find(':') + 1, nullptr, 10);
        if (buffer_.size() < end + 4 + length) return std::nullopt;
        std::string body = buffer_.substr(end + 4, length);
        buffer_.erase(0, end + 4 + length);
        return body;
    }
    pid_t pid_ = -1;
    int to_ = -1, from_ = -1;
    std::string buffer_;
};

}  // namespace

bool measure_lsp_recheck(const std::string& dir, const std::string& armlint, int runs) {
    const std::string root = dir + "/lsp-pack";
    const Pack pack = write_pack(root);
    const long lines = std::count(pack.text.begin(), pack.text.end(), '\n');
    if (run_process({armlint, "check", "-q", pack.armature}, root).exit_code != 0) {
        fmt::print(stderr, "armlint_bench: the LSP benchmark's armature is not clean\n");
        return false;
    }
    const int repeats = std::max(5, runs * 5);
    double process = 1e300;
    for (int i = 0; i < repeats; ++i)
        process =
            std::min(process, run_process({armlint, "check", "-q", pack.armature}, root).seconds);
    signal(SIGPIPE, SIG_IGN);
    Server server(armlint);
    const std::string uri = "file://" + pack.armature;
    server.send(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{"capabilities":{}}})");
    server.send(R"({"jsonrpc":"2.0","method":"initialized","params":{}})");
    server.send(
        R"({"jsonrpc":"2.0","method":"textDocument/didOpen","params":{"textDocument":{"uri":)" +
        json_string(uri) + R"(,"languageId":"json","version":1,"text":)" + json_string(pack.text) +
        "}}}");
    if (!server.wait_for(uri, 1)) return false;
    std::vector<double> latencies;
    for (int v = 2; v < 2 + repeats; ++v) {
        // One character: the first sample's digit, 0 <-> 1 (the file stays clean).
        const std::string digit = v % 2 ? "0" : "1";
        const double start = now_seconds();
        server.send(fmt::format(
            R"({{"jsonrpc":"2.0","method":"textDocument/didChange","params":{{"textDocument":{{"uri":{},"version":{}}},"contentChanges":[{{"range":{{"start":{{"line":{},"character":12}},"end":{{"line":{},"character":13}}}},"text":"{}"}}]}}}})",
            json_string(uri), v, pack.sample_line, pack.sample_line, digit));
        if (!server.wait_for(uri, v)) return false;
        latencies.push_back(now_seconds() - start);
    }
    std::sort(latencies.begin(), latencies.end());
    const double best = latencies.front(), median = latencies[latencies.size() / 2];
    fmt::print("\nlanguage server ({}-line armature with its model and an ASM, best of {})\n",
               lines, repeats);
    fmt::print("  {:<42} {:>10.2f} ms\n", "armlint check FILE (whole process)", process * 1e3);
    fmt::print("  {:<42} {:>10.2f} ms (median {:.2f} ms)\n",
               "armlint lsp: one-character change -> diagnostics", best * 1e3, median * 1e3);
    const double ratio = best / process;
    fmt::print("  {:<44} {:>12} {:>10}   {}\n", "lsp re-check / armlint check process",
               fmt::format("{:.2f}", ratio), "<= 0.50", ratio <= 0.5 ? "PASS" : "FAIL");
    return ratio <= 0.5;
}

}  // namespace armlint::bench
