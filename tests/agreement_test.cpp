// What `check` passes, `sample` plays without a Forge exception: every state of every sample ASM
// (and of every corpus ASM, when ../shared/corpus is here) whose file has no error is played with
// `sample --poll` over four cycles, each parameter from the mod's code set to 1. A run-time
// exception there (a `!transition:` Forge cannot take, an unresolved name, a hang) would be an
// error `check` missed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;

// "…: a, b, c" at the end of the first line of `text`, after `marker`.
std::vector<std::string> listed_after(const std::string& text, const std::string& marker) {
    std::vector<std::string> names;
    const std::size_t at = text.find(marker);
    if (at == std::string::npos) return names;
    std::string list = text.substr(at + marker.size());
    list = list.substr(0, list.find('\n'));
    if (list == "(none)") return names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        if (name.starts_with(' ')) name.erase(0, 1);
        names.push_back(name);
    }
    return names;
}

std::string poll_windows() {
    std::string windows;
    for (int i = 0; i < 80; ++i) {  // 0:0.05, 0.05:0.1, ... 3.95:4
        windows +=
            (i == 0 ? "" : ",") + std::to_string(i * 0.05) + ":" + std::to_string((i + 1) * 0.05);
    }
    return windows;
}

struct Played {
    std::size_t files = 0, states = 0;
    std::vector<std::string> failures;
};

void play_every_state(const std::string& file, Played& played) {
    if (run_armlint({"check", "-q", file}).exit_code != 0) return;  // sample refuses it
    ++played.files;
    const auto states = run_armlint({"sample", file, "--state", "\x01"});
    const auto params = run_armlint({"sample", file, "--param", "\x01=1"});
    std::vector<std::string> args_params;
    for (const std::string& p : listed_after(params.err, "from the mod's code are: ")) {
        args_params.push_back("--param");
        args_params.push_back(p + "=1");
    }
    for (const std::string& state : listed_after(states.err, "its states are: ")) {
        std::vector<std::string> args = {"sample", file,     "--state",
                                         state,    "--poll", poll_windows()};
        args.insert(args.end(), args_params.begin(), args_params.end());
        const auto run = run_armlint(args);
        ++played.states;
        if (run.exit_code != 0) {
            played.failures.push_back(file + " --state " + state + ": exit " +
                                      std::to_string(run.exit_code) + "\n" + run.err);
        }
    }
}

std::vector<std::string> asms_below(const fs::path& root) {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (entry.path().extension() != ".json") continue;
        if (entry.path().string().find("/asms/") == std::string::npos) continue;
        files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(Agreement, EverySampleStateCheckPassesPlaysWithoutAForgeException) {
    Played played;
    for (const std::string& file : asms_below(fs::path(testing::source_dir()) / "samples"))
        play_every_state(file, played);
    EXPECT_GE(played.files, 1u);  // asmdemo's fan (the others have errors on purpose)
    EXPECT_GE(played.states, 3u);
    EXPECT_TRUE(played.failures.empty()) << ::testing::PrintToString(played.failures);
}

TEST(Agreement, EveryCorpusStateCheckPassesPlaysWithoutAForgeException) {
    const fs::path corpus = fs::path(ARMLINT_SHARED_DIR) / "corpus";
    if (!fs::is_directory(corpus)) GTEST_SKIP() << corpus << " is not here";
    Played played;
    for (const std::string& file : asms_below(corpus))
        play_every_state(file, played);
    EXPECT_GE(played.files, 20u);
    EXPECT_TRUE(played.failures.empty()) << ::testing::PrintToString(played.failures);
    std::printf("agreement: %zu states of %zu corpus ASMs played\n", played.states, played.files);
}

}  // namespace
}  // namespace armlint
