#include "measure.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <rapidjson/reader.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <memory>

#include "armlint/check.hpp"
#include "armlint/source.hpp"
#include "json/chunked_stream.hpp"
#include "json/reader_flags.hpp"

namespace armlint::bench {

double now_seconds() {
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

PassResult bare_pass(const std::vector<std::string>& files) {
    PassResult result;
    const std::size_t chunk_size = CheckOptions{}.chunk_size;
    const double start = now_seconds();
    for (const std::string& path : files) {
        std::string error;
        std::unique_ptr<FileSource> source = FileSource::open(path, error);
        if (!source) {
            ++result.failures;
            continue;
        }
        json::ChunkedStream stream(*source, chunk_size);
        rapidjson::BaseReaderHandler<> handler;
        rapidjson::Reader reader;
        if (reader.Parse<json::kBareReaderFlags>(stream, handler).IsError()) ++result.failures;
    }
    result.seconds = now_seconds() - start;
    return result;
}

PassResult check_pass(const std::vector<std::string>& files) {
    PassResult result;
    const double start = now_seconds();
    for (const std::string& path : files) {
        std::string error;
        std::unique_ptr<FileSource> source = FileSource::open(path, error);
        if (!source) {
            ++result.failures;
            continue;
        }
        // Each file as the kind `armlint check` would check it as (its folder says).
        const FileKind kind =
            path.find("/models/") != std::string::npos ? FileKind::block_model : FileKind::armature;
        FileCheck checked = check_file(*source, kind, CheckOptions{});
        if (!checked.facts.syntax_ok) ++result.failures;
        Tally tally;
        checked.sink.take_diagnostics(tally);
        result.diagnostics += tally.total();
    }
    result.seconds = now_seconds() - start;
    return result;
}

namespace {

ProcessResult wait_for(pid_t pid, double start) {
    ProcessResult result;
    int status = 0;
    struct rusage usage {};
    while (wait4(pid, &status, 0, &usage) < 0) {
        if (errno != EINTR) return result;
    }
    result.seconds = now_seconds() - start;
    result.max_rss_kb = usage.ru_maxrss;
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    return result;
}

// A child starts with this process's resident pages (fork copies them, and exec keeps the
// high-water mark), so hand freed heap back to the system first: the child's peak is then its
// own plus this process's small live set (which the benchmark reports as the fork baseline).
void shrink_before_fork() {
    malloc_trim(0);
}

// execv's argument list for `argv` (pointers into its strings, ending with nullptr).
std::vector<char*> exec_args(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    return args;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& cwd,
                          bool hide_stderr) {
    std::vector<char*> args = exec_args(argv);
    shrink_before_fork();
    const double start = now_seconds();
    const pid_t pid = fork();
    if (pid < 0) return {};
    if (pid == 0) {
        if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
        const int null = open("/dev/null", O_WRONLY);
        if (null >= 0) {
            dup2(null, STDOUT_FILENO);
            if (hide_stderr) dup2(null, STDERR_FILENO);
        }
        execv(args[0], args.data());
        _exit(127);
    }
    return wait_for(pid, start);
}

ProcessResult run_until_lines(const std::vector<std::string>& argv, const std::string& cwd,
                              int lines) {
    std::vector<char*> args = exec_args(argv);
    int out[2];
    if (pipe(out) != 0) return {};
    shrink_before_fork();
    const double start = now_seconds();
    const pid_t pid = fork();
    if (pid < 0) {
        close(out[0]), close(out[1]);
        return {};
    }
    if (pid == 0) {
        if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
        dup2(out[1], STDOUT_FILENO);
        close(out[0]), close(out[1]);
        signal(SIGPIPE, SIG_DFL);
        execv(args[0], args.data());
        _exit(127);
    }
    close(out[1]);
    char buffer[4096];
    for (int seen = 0; seen < lines;) {
        const ssize_t n = read(out[0], buffer, sizeof buffer);
        if (n <= 0) break;
        seen += static_cast<int>(std::count(buffer, buffer + n, '\n'));
    }
    close(out[0]);
    return wait_for(pid, start);
}

ProcessResult run_in_child(const std::function<int()>& body) {
    shrink_before_fork();
    const double start = now_seconds();
    const pid_t pid = fork();
    if (pid < 0) return {};
    if (pid == 0) _exit(body());
    return wait_for(pid, start);
}

}  // namespace armlint::bench
