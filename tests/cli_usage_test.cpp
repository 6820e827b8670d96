// The command line itself: the nearest command or option for a typo, `armlint help [COMMAND]`,
// list options that take comma lists and repetition everywhere, and help that shows the syntax.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

using testing::run_armlint;

const char* kMixed = R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {
  "joint_clips": {"lid": [{"variable": "offset_q", "type": "uniform",
  "interpolation": "linear", "samples": [0, 0.5]}]}, "events": {}, "speed": 2}}})";

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Usage, UnknownCommandSuggestsTheNearest) {
    const auto run = run_armlint({"chek"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.err, "armlint: unknown command 'chek'; did you mean 'check'?\n");
    const auto far = run_armlint({"lint"});
    EXPECT_EQ(far.exit_code, 2);
    EXPECT_NE(
        far.err.find("the commands are check, sample, rules, explain, schema, plot, preview, help"),
        std::string::npos)
        << far.err;
}

TEST(Usage, UnknownTopLevelOptionSuggestsTheNearestFlag) {
    const auto run = run_armlint({"--verbose"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("unknown option '--verbose'; did you mean '--version'?"),
              std::string::npos)
        << run.err;
    const auto misplaced = run_armlint({"--format", "json"});
    EXPECT_EQ(misplaced.exit_code, 2);
    EXPECT_NE(misplaced.err.find("write 'armlint check --format ...'"), std::string::npos)
        << misplaced.err;
    EXPECT_EQ(run_armlint({}).exit_code, 2);
}

TEST(Usage, UnknownOptionOfACommandSuggestsItsNearestOption) {
    const auto run = run_armlint({"check", "--statistic", "-"}, kMixed);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("'--statistic': did you mean '--statistics'?"), std::string::npos)
        << run.err;
}

TEST(Usage, HelpCommandPrintsTheSameHelpAsTheFlag) {
    const auto help = run_armlint({"help"});
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_EQ(help.out, run_armlint({"--help"}).out);
    for (const char* command : {"check", "sample", "rules", "explain", "schema"}) {
        const auto one = run_armlint({"help", command});
        EXPECT_EQ(one.exit_code, 0) << command;
        EXPECT_EQ(one.out, run_armlint({command, "--help"}).out) << command;
        EXPECT_NE(one.out.find(std::string("Usage: armlint ") + command), std::string::npos);
    }
    const auto unknown = run_armlint({"help", "chek"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("did you mean 'check'?"), std::string::npos);
    // man and completion are commands like the others.
    EXPECT_EQ(run_armlint({"help", "man"}).exit_code, 0);
    EXPECT_EQ(run_armlint({"help", "completion"}).exit_code, 0);
}

// The commands --help lists: the names in its "Subcommands" section.
std::vector<std::string> listed_commands() {
    const std::string help = run_armlint({"--help"}).out;
    std::vector<std::string> names;
    std::istringstream lines(help.substr(help.find("Subcommands:")));
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line) && line.starts_with("  ")) {
        names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
    return names;
}

TEST(Usage, HelpHelpAndTheManPageNameEveryCommand) {
    const std::vector<std::string> commands = listed_commands();
    for (const char* command : {"check", "sample", "rules", "explain", "schema", "plot", "preview",
                                "help", "man", "completion", "lsp"}) {
        EXPECT_NE(std::find(commands.begin(), commands.end(), command), commands.end()) << command;
    }
    std::string named = "The command: ";
    for (std::size_t i = 0; i < commands.size(); ++i)
        named += (i == 0 ? "" : i + 1 == commands.size() ? " or " : ", ") + commands[i];
    const std::string help = run_armlint({"help", "help"}).out;
    EXPECT_NE(help.find(named), std::string::npos) << named << "\n" << help;
    const std::string man = run_armlint({"man"}).out;
    for (const std::string& command : commands)
        EXPECT_NE(man.find(".SS \"armlint " + command + "\""), std::string::npos) << command;
}

// Every option that takes a value shows its value's name in the man page, as --help does.
TEST(Usage, ManPageNamesTheValueOfEveryOption) {
    const std::string man = run_armlint({"man"}).out;
    for (const char* command : {"check", "sample", "rules", "plot", "preview", "completion"}) {
        const std::string help = run_armlint({"help", command}).out;
        std::istringstream lines(help);
        const std::regex value_option(R"(^  (?:-\w,)?--([a-z-]+) (\S+))");
        for (std::string line; std::getline(lines, line);) {
            std::smatch m;
            if (!std::regex_search(line, m, value_option)) continue;
            std::string roff_name;
            for (char c : m[1].str())
                roff_name += c == '-' ? std::string("\\-") : std::string(1, c);
            const std::string head = "\\-\\-" + roff_name + "\\fR \\fI";
            EXPECT_NE(man.find(head), std::string::npos)
                << command << " --" << m[1] << " has no value name in the man page";
        }
    }
    EXPECT_NE(man.find("\\fB\\-\\-view\\fR \\fIiso|front|side|top\\fR"), std::string::npos);
    const std::string preview = run_armlint({"help", "preview"}).out;
    for (const char* words :
         {"iso (default", "front (from the north)", "side (from the east)", "top (from above"}) {
        EXPECT_NE(preview.find(words), std::string::npos) << words << "\n" << preview;
    }
}

TEST(Usage, CheckHelpSaysItReadsArmaturesAsmsAndModels) {
    const std::string help = run_armlint({"help", "check"}).out;
    for (const char* folder : {"armatures/", "asms/", "models/", "`asms`"})
        EXPECT_NE(help.find(folder), std::string::npos) << folder << "\n" << help;
    EXPECT_NE(run_armlint({"--help"}).out.find("asms/"), std::string::npos);
}

TEST(Usage, HelpShowsTheRealSyntax) {
    const std::string check = run_armlint({"help", "check"}).out;
    for (const char* syntax :
         {"[PATH...]", "--format FORMAT[=PATH]", "--select CODE[,CODE...]",
          "--ignore CODE[,CODE...]", "--severity error|warning|info", "--max-warnings N",
          "-j,--jobs N", "comma-separated", "0 (the default) means one per core"}) {
        EXPECT_NE(check.find(syntax), std::string::npos) << syntax << "\n" << check;
    }
    const std::string sample = run_armlint({"help", "sample"}).out;
    for (const char* syntax : {"--clip NAME[,NAME...]", "--joint NAME[,NAME...]", "--at T[,T...]",
                               "--poll FROM:TO[,FROM:TO...]"}) {
        EXPECT_NE(sample.find(syntax), std::string::npos) << syntax << "\n" << sample;
    }
}

TEST(ListOptions, SelectTakesCommasAndRepetitionAlike) {
    const auto commas =
        run_armlint({"check", "--format", "concise", "-q", "--select", "V401,K102", "-"}, kMixed);
    const auto repeated = run_armlint(
        {"check", "--format", "concise", "-q", "--select", "V401", "--select", "K102", "-"},
        kMixed);
    EXPECT_EQ(lines(commas.out), 2u) << commas.out;
    EXPECT_EQ(commas.out, repeated.out);
    const auto ignored = run_armlint(
        {"check", "--format", "concise", "-q", "--ignore", "V401", "--ignore", "K102,C301", "-"},
        kMixed);
    EXPECT_EQ(ignored.out, "");
}

TEST(ListOptions, ASecondWordAfterSelectIsNotReadAsAPath) {
    const auto run = run_armlint({"check", "--select", "E507", "C301", "."});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(run.out.empty()) << run.out;  // nothing was checked
    EXPECT_EQ(run.err,
              "armlint: 'C301' is not a file or folder but a rule; --select takes one value at a "
              "time: write '--select E507,C301' or '--select E507 --select C301'\n");
    const auto named = run_armlint({"check", "unknown-variable"});
    EXPECT_EQ(named.exit_code, 2);
    EXPECT_NE(named.err.find("'unknown-variable' is not a file or folder but a rule"),
              std::string::npos);
}

TEST(ListOptions, SampleListsTakeCommasAndRepetitionAlike) {
    const std::vector<std::string> base = {"sample", "samples/good/piston.json", "--format", "csv"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        const auto run = run_armlint(args);
        EXPECT_EQ(run.exit_code, 0) << run.err;
        return run.out;
    };
    EXPECT_EQ(with({"--clip", "extend,retract"}), with({"--clip", "extend", "--clip", "retract"}));
    EXPECT_EQ(with({"--joint", "head,rod"}), with({"--joint", "head", "--joint", "rod"}));
    EXPECT_EQ(with({"--at", "0,0.5"}), with({"--at", "0", "--at", "0.5"}));
    EXPECT_EQ(with({"--poll", "0:0.5,0.5:1"}), with({"--poll", "0:0.5", "--poll", "0.5:1"}));
    EXPECT_NE(with({"--clip", "extend,retract"}), with({"--clip", "extend"}));
    const auto spaced =
        run_armlint({"sample", "samples/good/piston.json", "--clip", "extend", "retract"});
    EXPECT_EQ(spaced.exit_code, 2);
    EXPECT_NE(spaced.err.find("--clip takes one value at a time: write '--clip extend,retract'"),
              std::string::npos)
        << spaced.err;
}

TEST(Jobs, ZeroMeansOnePerCoreAndGivesTheSameOutput) {
    auto check = [](const char* jobs) {
        std::vector<std::string> args = {"check", "-j", jobs};
        for (const std::string& f : testing::json_files_in(testing::source_dir() + "/samples/bad"))
            args.push_back(f);
        return run_armlint(args);
    };
    const auto zero = check("0");
    EXPECT_EQ(zero.exit_code, 1);
    EXPECT_NE(zero.out.find("error[V401]"), std::string::npos);
    EXPECT_EQ(zero.out, check("1").out);
    EXPECT_EQ(run_armlint({"check", "-j", "-1", "-"}, "{}").exit_code, 2);
}

}  // namespace
}  // namespace armlint
