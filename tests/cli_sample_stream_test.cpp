// `armlint sample` through the real binary as a stream: a reader that goes away (`| head`)
// ends the run quietly, and --steps has a documented maximum.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

struct ClosedEarly {
    std::string read;  // what the reader took before closing
    std::string err;
    int status = 0;
};

// Runs armlint as `armlint ARGS | head -1` would: standard output a pipe, SIGPIPE at its default
// action (as a shell leaves it), the pipe closed once `enough` says what was read is enough.
ClosedEarly run_until_closed(const std::vector<std::string>& args,
                             bool (*enough)(const std::string&)) {
    int out_pipe[2], err_pipe[2];
    if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) return {"", "pipe failed", -1};
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(out_pipe[1], 1), dup2(err_pipe[1], 2);
        for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]})
            close(fd);
        if (chdir(ARMLINT_SOURCE_DIR) != 0) _exit(127);
        std::signal(SIGPIPE, SIG_DFL);
        std::vector<char*> argv{const_cast<char*>(ARMLINT_BINARY)};
        for (const std::string& a : args)
            argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        alarm(testing::kHangGuardSeconds);  // a run that does not stop fails, never hangs
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(out_pipe[1]), close(err_pipe[1]);
    ClosedEarly result;
    char buffer[4096];
    while (!enough(result.read)) {
        const ssize_t n = read(out_pipe[0], buffer, sizeof buffer);
        if (n <= 0) break;
        result.read.append(buffer, static_cast<std::size_t>(n));
    }
    close(out_pipe[0]);
    for (ssize_t n; (n = read(err_pipe[0], buffer, sizeof buffer)) > 0;)
        result.err.append(buffer, static_cast<std::size_t>(n));
    close(err_pipe[0]);
    waitpid(pid, &result.status, 0);
    return result;
}

bool has_a_line(const std::string& read) {
    return read.find('\n') != std::string::npos;
}

bool has_bytes(const std::string& read) {
    return read.size() >= 64;
}

// 16,777,216 steps would print for minutes: a reader that stops after the first line ends the
// run at once, with exit status 0 and nothing on standard error, in every format.
TEST(SampleStreamCli, AClosedPipeEndsTheRunQuietly) {
    const std::vector<std::string> base = {
        "sample", "samples/good/piston.json", "--steps", "16777216", "--matrix", "--format"};
    for (const char* format : {"table", "csv", "json"}) {
        std::vector<std::string> args = base;
        args.push_back(format);
        const ClosedEarly run =
            run_until_closed(args, std::string(format) == "json" ? has_bytes : has_a_line);
        ASSERT_TRUE(WIFEXITED(run.status)) << format << ": killed by signal "
                                           << (WIFSIGNALED(run.status) ? WTERMSIG(run.status) : 0);
        EXPECT_EQ(WEXITSTATUS(run.status), 0) << format;
        EXPECT_EQ(run.err, "") << format;
        const std::string first = run.read.substr(0, run.read.find('\n'));
        const std::string expected =
            std::string(format) == "table" ? "file: samples/good/piston.json"
            : std::string(format) == "csv" ? "clip,t,joint,variable,value"
                                           : R"({"file":"samples/good/piston.json","clips":[)";
        EXPECT_EQ(run.read.rfind(expected, 0), 0u) << format << ": " << first;
    }
}

TEST(SampleStreamCli, StepsAboveTheMaximumAreAUsageError) {
    const auto over = run_armlint({"sample", "samples/good/piston.json", "--steps", "16777217"});
    EXPECT_EQ(over.exit_code, 2);
    EXPECT_EQ(over.out, "");
    EXPECT_NE(over.err.find("--steps must be at most 16777216"), std::string::npos) << over.err;
    // Far above it too (more than an int holds), and for an ASM.
    const auto huge = run_armlint({"sample", "samples/good/piston.json", "--steps", "9000000000"});
    EXPECT_EQ(huge.exit_code, 2);
    EXPECT_NE(huge.err.find("at most 16777216"), std::string::npos) << huge.err;
    const auto state_machine = run_armlint(
        {"sample", "samples/pack/assets/asmpack/asms/block/crusher.json", "--steps", "16777217"});
    EXPECT_EQ(state_machine.exit_code, 2);
    EXPECT_NE(state_machine.err.find("at most 16777216"), std::string::npos) << state_machine.err;
    // The maximum itself is accepted (cut short here with --at, which wins over --steps).
    const auto at_max =
        run_armlint({"sample", "samples/good/piston.json", "--steps", "16777216", "--at", "0.5"});
    EXPECT_EQ(at_max.exit_code, 0) << at_max.err;
    const auto help = run_armlint({"sample", "--help"});
    EXPECT_NE(help.out.find("at most 16777216"), std::string::npos) << help.out;
}

// The last times of a long run are the ones the list of times used to give: t = (N-1)/N.
TEST(SampleStreamCli, ManyStepsEndAtTheLastStep) {
    const auto run =
        run_armlint({"sample", "samples/good/piston.json", "--steps", "100000", "--format", "csv"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string last_row = run.out.substr(run.out.rfind('\n', run.out.size() - 2) + 1);
    EXPECT_NE(last_row.find(",0.99999,"), std::string::npos) << last_row;
}

}  // namespace
}  // namespace armlint
