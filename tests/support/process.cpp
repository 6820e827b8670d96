#include "support/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

namespace armlint::testing {

namespace {

void drain(int in_fd, int out_fd, int err_fd, const InputPieces& input, ProcessResult& result) {
    std::string_view pending = input ? input() : std::string_view();
    if (pending.empty()) close(in_fd), in_fd = -1;
    char buffer[65536];
    while (out_fd >= 0 || err_fd >= 0) {
        pollfd fds[3] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}, {in_fd, POLLOUT, 0}};
        if (poll(fds, 3, -1) < 0) break;
        for (int i = 0; i < 2; ++i) {
            int& fd = i == 0 ? out_fd : err_fd;
            if (fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
            ssize_t n = read(fd, buffer, sizeof buffer);
            if (n <= 0) {
                close(fd), fd = -1;
            } else {
                (i == 0 ? result.out : result.err).append(buffer, static_cast<std::size_t>(n));
            }
        }
        if (in_fd >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
            ssize_t n = write(in_fd, pending.data(), pending.size());
            if (n > 0) pending.remove_prefix(static_cast<std::size_t>(n));
            if (n > 0 && pending.empty()) pending = input();
            if (n <= 0 || pending.empty()) close(in_fd), in_fd = -1;
        }
    }
    if (in_fd >= 0) close(in_fd);
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const InputPieces& input,
                          const std::vector<std::string>& env, const std::string& cwd) {
    int in_pipe[2], out_pipe[2], err_pipe[2];
    if (pipe(in_pipe) || pipe(out_pipe) || pipe(err_pipe)) return {};
    pid_t pid = fork();
    if (pid == 0) {
        dup2(in_pipe[0], 0), dup2(out_pipe[1], 1), dup2(err_pipe[1], 2);
        for (int fd :
             {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
            close(fd);
        }
        if (chdir(cwd.empty() ? ARMLINT_SOURCE_DIR : cwd.c_str()) != 0) _exit(127);
        for (const std::string& e : env) {
            if (e.find('=') == std::string::npos) {
                unsetenv(e.c_str());
            } else {
                putenv(const_cast<char*>(e.c_str()));
            }
        }
        std::vector<char*> args;
        for (const std::string& a : argv)
            args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        alarm(kHangGuardSeconds);  // kept across exec; SIGALRM's default action ends the child
        execv(args[0], args.data());
        _exit(127);
    }
    close(in_pipe[0]), close(out_pipe[1]), close(err_pipe[1]);
    signal(SIGPIPE, SIG_IGN);
    ProcessResult result;
    drain(in_pipe[1], out_pipe[0], err_pipe[0], input, result);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    result.max_rss_kib = usage.ru_maxrss;
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    result.hung = result.signal == SIGALRM;
    return result;
}

ProcessResult run_armlint(const std::vector<std::string>& args, const std::string& input,
                          const std::vector<std::string>& env, const std::string& cwd) {
    std::vector<std::string> argv{ARMLINT_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    bool given = false;
    auto once = [&]() -> std::string_view {
        if (given) return {};
        given = true;
        return input;
    };
    return run_process(argv, once, env, cwd);
}

}  // namespace armlint::testing
