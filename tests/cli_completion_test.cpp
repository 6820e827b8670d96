// `armlint completion bash|zsh|fish`, run in the real shells: bash drives the completion
// function as the shell would; fish answers `complete -C`; zsh (and fish) check their script's
// syntax. A shell that is not installed skips its test (tests never install one).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::run_armlint;
using testing::run_process;

const std::string kPress = "samples/pack/assets/armlint_demo/armatures/block/press.json";
const std::string kFan = "samples/pack/assets/asmdemo/asms/block/fan.json";

// The shell's path, as `command -v` finds it; empty when it is not installed.
std::string find_shell(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const std::filesystem::path candidate = std::filesystem::path(dir) / name;
        if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
}

testing::ProcessResult run_shell(const std::vector<std::string>& argv,
                                 const std::vector<std::string>& env = {}) {
    return run_process(
        argv, [] { return std::string_view(); }, env);
}

// The script for `shell`, in a temporary file.
class Script {
  public:
    explicit Script(const std::string& shell) : dir_("completion-" + shell) {
        const auto run = run_armlint({"completion", shell});
        EXPECT_EQ(run.exit_code, 0) << run.err;
        path_ = dir_.write("armlint." + shell, run.out);
    }
    const std::string& path() const { return path_; }
    const testing::TempDir& dir() const { return dir_; }

  private:
    testing::TempDir dir_;
    std::string path_;
};

// What bash's completion function offers for the words after `armlint` (the last one is the
// word being completed), one a line. The binary is named by its path, as `./build/armlint`.
std::string bash_offers(const Script& script, const std::vector<std::string>& words) {
    std::vector<std::string> argv = {
        find_shell("bash"),
        "-c",
        "source \"$1\"; shift; COMP_WORDS=(\"$@\"); COMP_CWORD=$(($# - 1)); _armlint; "
        "printf '%s\\n' \"${COMPREPLY[@]}\"",
        "_",
        script.path(),
        ARMLINT_BINARY};
    argv.insert(argv.end(), words.begin(), words.end());
    const auto run = run_shell(argv);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    return run.out == "\n" ? "" : run.out;
}

TEST(Completion, IsListedInHelpForEveryShell) {
    const auto help = run_armlint({"--help"});
    EXPECT_NE(help.out.find("completion"), std::string::npos) << help.out;
    const auto one = run_armlint({"help", "completion"});
    EXPECT_EQ(one.exit_code, 0);
    EXPECT_NE(one.out.find("bash|zsh|fish"), std::string::npos) << one.out;
    EXPECT_EQ(run_armlint({"completion", "tcsh"}).exit_code, 2);
}

TEST(Completion, BashRegistersAndCompletesCommandsAndFixedValues) {
    ASSERT_FALSE(find_shell("bash").empty());
    const Script script("bash");
    const auto registered = run_shell(
        {find_shell("bash"), "-c", "source \"$1\"; complete -p armlint", "_", script.path()});
    EXPECT_EQ(registered.out, "complete -o filenames -F _armlint armlint\n");
    const std::string commands = bash_offers(script, {""});
    for (const char* command : {"check\n", "plot\n", "preview\n", "completion\n", "help\n"})
        EXPECT_NE(commands.find(command), std::string::npos) << command << commands;
    EXPECT_EQ(bash_offers(script, {"preview", kPress, "--view", ""}), "iso\nfront\nside\ntop\n");
    EXPECT_EQ(bash_offers(script, {"preview", kPress, "--view", "s"}), "side\n");
    EXPECT_EQ(bash_offers(script, {"check", "--severity", ""}), "error\nwarning\ninfo\n");
    EXPECT_EQ(bash_offers(script, {"completion", ""}), "bash\nzsh\nfish\n");
    // A list: the item after the last comma completes, the ones before it are kept.
    const std::string codes = bash_offers(script, {"check", "--select", "V401,K10"});
    EXPECT_NE(codes.find("V401,K102\n"), std::string::npos) << codes;
    EXPECT_EQ(codes.find("\nK10"), std::string::npos) << codes;
    // A number or a time completes nothing, not the files of the current folder.
    EXPECT_EQ(bash_offers(script, {"preview", kPress, "--frames", ""}), "");
    EXPECT_EQ(bash_offers(script, {"sample", kPress, "--at", ""}), "");
    // A path does complete files.
    EXPECT_NE(bash_offers(script, {"check", "--config", "READ"}).find("README.md"),
              std::string::npos);
}

TEST(Completion, BashCompletesClipJointAndStateNamesFromTheFile) {
    const Script script("bash");
    EXPECT_EQ(bash_offers(script, {"plot", "samples/good/piston.json", "--clip", ""}),
              "extend\nretract\n");
    // A list: the item after the comma.
    EXPECT_EQ(bash_offers(script, {"plot", "samples/good/piston.json", "--clip", "extend,r"}),
              "extend,retract\n");
    // The file comes after options and their values.
    EXPECT_EQ(
        bash_offers(script, {"sample", "--at", "0", "samples/good/piston.json", "--joint", "h"}),
        "head\n");
    EXPECT_EQ(bash_offers(script, {"preview", kPress, "--clip", ""}), "open\nwork\n");
    EXPECT_EQ(bash_offers(script, {"sample", kFan, "--state", ""}), "idle\nspinning\nstopped\n");
    // No file yet: nothing, and no file names either.
    EXPECT_EQ(bash_offers(script, {"plot", "--clip", ""}), "");
}

TEST(Completion, BashNeverRunsWhatANameInTheFileSays) {
    const Script script("bash");
    const std::string marker = (script.dir().path() / "ran").string();
    const std::string clip = "$(touch " + marker + ")";
    const std::string file = script.dir().write(
        "odd.json", "{\"joints\": {\"a\": {\"0\": [1]}}, \"clips\": {\"" + clip +
                        "\": {\"loop\": true, \"joint_clips\": {}, \"events\": {}}}}");
    EXPECT_EQ(bash_offers(script, {"plot", file, "--clip", ""}), clip + "\n");
    EXPECT_EQ(bash_offers(script, {"plot", file, "--clip", "$"}), clip + "\n");
    EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST(Completion, SampleListPrintsTheNamesCompletionReads) {
    const auto clips = run_armlint({"sample", "samples/good/piston.json", "--list", "clips"});
    EXPECT_EQ(clips.exit_code, 0) << clips.err;
    EXPECT_EQ(clips.out, "extend\nretract\n");
    EXPECT_EQ(run_armlint({"sample", "samples/good/piston.json", "--list", "joints"}).out,
              "head\nrod\n");
    const auto states = run_armlint({"sample", kFan, "--list", "states"});
    EXPECT_EQ(states.exit_code, 0) << states.err;
    EXPECT_EQ(states.out, "idle\nspinning\nstopped\n");
    const auto wrong = run_armlint({"sample", kFan, "--list", "clips"});
    EXPECT_EQ(wrong.exit_code, 2);
    EXPECT_NE(wrong.err.find("armlint: --list clips: "), std::string::npos) << wrong.err;
    EXPECT_EQ(run_armlint({"sample", "samples/good/piston.json", "--list", "states"}).exit_code, 2);
}

TEST(Completion, FishCompletesFixedValuesAndNames) {
    const std::string fish = find_shell("fish");
    if (fish.empty()) GTEST_SKIP() << "fish is not installed";
    const Script script("fish");
    const auto syntax = run_shell({fish, "-n", script.path()});
    EXPECT_EQ(syntax.exit_code, 0) << syntax.err;
    // `armlint` is found on PATH, as an installed one is.
    const std::string bin = std::filesystem::path(ARMLINT_BINARY).parent_path().string();
    auto offers = [&](const std::string& line) {
        const auto run =
            run_shell({fish, "--no-config", "-c", "source $argv[1]; complete -C $argv[2]",
                       script.path(), line},
                      {"PATH=" + bin + ":" + std::getenv("PATH"), "HOME=" + script.dir().str()});
        EXPECT_EQ(run.exit_code, 0) << run.err;
        std::string words;
        std::istringstream lines(run.out);
        for (std::string l; std::getline(lines, l);)
            words += l.substr(0, l.find('\t')) + "\n";
        return words;
    };
    EXPECT_EQ(offers("armlint preview " + kPress + " --view "), "front\niso\nside\ntop\n");
    EXPECT_EQ(offers("armlint plot samples/good/piston.json --clip "), "extend\nretract\n");
    EXPECT_EQ(offers("armlint plot samples/good/piston.json --clip extend,"),
              "extend,extend\nextend,retract\n");
    EXPECT_EQ(offers("armlint preview " + kPress + " --frames "), "");
    EXPECT_NE(offers("armlint comp").find("completion\n"), std::string::npos);
}

TEST(Completion, ZshScriptIsValid) {
    const std::string zsh = find_shell("zsh");
    if (zsh.empty()) GTEST_SKIP() << "zsh is not installed";
    const Script script("zsh");
    EXPECT_EQ(script.path().empty(), false);
    const auto syntax = run_shell({zsh, "-n", script.path()});
    EXPECT_EQ(syntax.exit_code, 0) << syntax.err;
    const auto text = run_armlint({"completion", "zsh"}).out;
    EXPECT_EQ(text.rfind("#compdef armlint\n", 0), 0u);
    EXPECT_NE(text.find("'--view=[The camera"), std::string::npos);
    EXPECT_NE(text.find(":value:(iso front side top)'"), std::string::npos);
    EXPECT_NE(text.find(":value:{_armlint_names list clips "), std::string::npos);
}

}  // namespace
}  // namespace armlint
