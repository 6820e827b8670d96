// The README tells the truth: its rule list is the rule table's, its example commands print what
// it shows, and it documents every option the binary has.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "armlint/report.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

TEST(Readme, RuleListMatchesTheRuleTable) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    const std::string begin = "<!-- rules:begin -->\n", end = "<!-- rules:end -->";
    const auto from = readme.find(begin), to = readme.find(end);
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    const std::string listed = readme.substr(from + begin.size(), to - from - begin.size());
    const auto run = testing::run_armlint({"rules", "--format", "markdown"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(listed, run.out) << "regenerate with: ./build/armlint rules --format markdown";
}

TEST(Readme, StartsWithTheTwoCommands) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    const std::string ci = testing::read_file(testing::source_dir() + "/.ci/run");
    EXPECT_NE(readme.find("```sh\nbash scripts/build && ./build/armlint check"), std::string::npos);
    EXPECT_NE(readme.find("\nbash scripts/test\n```"), std::string::npos);
    EXPECT_NE(ci.find("\nbash scripts/test\n"), std::string::npos);
}

struct Example {
    std::vector<std::string> args;  // after `$ armlint`
    std::string output;             // what the README shows below the command
};

// Every `$ armlint ...` command in a ```console block, with the lines printed after it.
std::vector<Example> console_examples(const std::string& readme) {
    std::vector<Example> examples;
    const std::string open = "```console\n", close = "```\n";
    for (auto at = readme.find(open); at != std::string::npos; at = readme.find(open, at)) {
        const auto end = readme.find(close, at + open.size());
        std::istringstream block(readme.substr(at + open.size(), end - at - open.size()));
        for (std::string line; std::getline(block, line);) {
            if (line.starts_with("$ armlint ")) {
                Example example;
                std::istringstream words(line.substr(10));
                for (std::string word; words >> word;)
                    example.args.push_back(word);
                examples.push_back(example);
            } else if (!examples.empty()) {
                examples.back().output += line + "\n";
            }
        }
        at = end;
    }
    return examples;
}

TEST(Readme, ExampleCommandsPrintWhatTheReadmeShows) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    const std::vector<Example> examples = console_examples(readme);
    ASSERT_GE(examples.size(), 2u);
    bool text_example = false;
    for (const Example& e : examples) {
        const auto run =
            testing::run_armlint(e.args, "", {"COLUMNS", "FORCE_COLOR", "CLICOLOR_FORCE"});
        std::string command;
        for (const std::string& a : e.args)
            command += " " + a;
        EXPECT_EQ(run.out, e.output) << "armlint" << command;
        text_example |=
            e.args == std::vector<std::string>{"check", "samples/bad/unknown-variable.json"};
    }
    EXPECT_TRUE(text_example) << "the text-output example runs on the sample it names";
}

// The long options of a command, from its real --help.
std::set<std::string> options_of(const std::string& command) {
    const auto help = testing::run_armlint({"help", command});
    std::set<std::string> options;
    const std::regex option(R"((^|[ ,])(--[a-z][a-z-]*))");
    std::istringstream lines(help.out);
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        // Only the option column: the text after it may mention other options.
        const std::string column = line.substr(0, std::min<std::size_t>(line.size(), 30));
        for (auto it = std::sregex_iterator(column.begin(), column.end(), option);
             it != std::sregex_iterator(); ++it) {
            options.insert((*it)[2]);
        }
    }
    options.erase("--help");
    return options;
}

TEST(Readme, DocumentsEveryOptionOfCheckAndSample) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    for (const char* command : {"check", "sample"}) {
        const std::set<std::string> options = options_of(command);
        EXPECT_GE(options.size(), 8u) << command;
        for (const std::string& option : options) {
            EXPECT_NE(readme.find("`" + option), std::string::npos)
                << "the README does not document " << command << " " << option;
        }
    }
    // The --format row names every format of the registry.
    const auto row = readme.find("| `--format FORMAT[=PATH]` |");
    ASSERT_NE(row, std::string::npos);
    const std::string format_row = readme.substr(row, readme.find('\n', row) - row);
    for (const OutputFormat& format : output_formats()) {
        EXPECT_NE(format_row.find("`" + std::string(format.name) + "`"), std::string::npos)
            << "the README's --format row lacks " << format.name;
    }
    EXPECT_NE(readme.find("`armlint rules --format markdown`"), std::string::npos);
    EXPECT_NE(readme.find("armlint help [COMMAND]"), std::string::npos);
}

TEST(Readme, PreCommitExampleSaysToPinATagOrACommit) {
    const std::string readme = testing::read_file(testing::source_dir() + "/README.md");
    EXPECT_TRUE(std::regex_search(
        readme, std::regex(R"(\n    rev: \S+  # pin a release tag or a commit SHA)")));
}

}  // namespace
}  // namespace armlint
