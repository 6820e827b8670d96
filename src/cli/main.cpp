#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "armlint/version.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace {

using namespace armlint::cli;

struct CommandEntry {
    const char* name;
    Runner (*add)(Parser& parser);
    bool describes_others = false;  // help, man and completion read every command
};

// Every command, in the order --help lists them.
constexpr CommandEntry kCommands[] = {
    {"check", add_check_command},     {"sample", add_sample_command},
    {"rules", add_rules_command},     {"explain", add_explain_command},
    {"schema", add_schema_command},   {"plot", add_plot_command},
    {"preview", add_preview_command}, {"help", add_help_command, true},
    {"man", add_man_command, true},   {"completion", add_completion_command, true},
    {"lsp", add_lsp_command},
};

// The command whose options alone the command line needs: the one it names first, unless that
// one describes the others. nullptr: every command is needed (--help, an unknown word, an option
// before any command, no command).
const CommandEntry* only_command(int argc, char** argv) {
    if (argc < 2) return nullptr;
    for (const CommandEntry& entry : kCommands) {
        if (std::strcmp(argv[1], entry.name) == 0) return entry.describes_others ? nullptr : &entry;
    }
    return nullptr;
}

// CLI11's message, and for extra arguments what the user probably meant.
int usage_error(const Parser& parser, const std::vector<std::string>& args,
                const ParseOutcome& outcome) {
    std::string message = outcome.error;
    const std::vector<Command> commands = parser.selected();
    if (outcome.unexpected_words) {
        for (const Command& sub : commands)
            message += extras_hint(sub.facts(), args, sub.remaining());
    }
    std::fprintf(stderr, "armlint: %s\n", message.c_str());
    const std::string command = commands.empty() ? "" : " " + commands.front().name();
    std::fprintf(stderr, "Run 'armlint help%s' for more information.\n", command.c_str());
    return kExitUsage;
}

// The end of a command's run. Its memory (a pack's facts and diagnostics, the option tables) is
// given back to the system with the process instead of being freed object by object, as
// clang's -disable-free does: a tenth of a 4,000-file check was its teardown. The sanitizer
// builds free everything, so that LeakSanitizer still sees every leak.
int end(int status) {
#if !defined(__SANITIZE_ADDRESS__)
    std::fflush(nullptr);
    std::_Exit(status);
#endif
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    // libzip converts every jar entry's DOS time with mktime(), and glibc re-reads
    // /etc/localtime (a stat under a process-wide lock) on each call while TZ is unset. Naming
    // the same file keeps the same local time and lets the threads read jars without that
    // lock. Done first, before any thread exists (setenv is not thread-safe).
    if (std::getenv("TZ") == nullptr) setenv("TZ", ":/etc/localtime", 0);
    Parser parser("armlint: " + std::string(kSummary), "armlint " + std::string(armlint::kVersion));
    // Start-up is most of a one-file run: only the named command's options are defined, and
    // `armlint --version` alone defines none.
    const bool version_only = argc == 2 && std::strcmp(argv[1], "--version") == 0;
    std::map<std::string, Runner, std::less<>> runners;
    const CommandEntry* only = only_command(argc, argv);
    if (only != nullptr) {
        runners[only->name] = only->add(parser);
    } else if (!version_only) {
        for (const CommandEntry& entry : kCommands)
            runners[entry.name] = entry.add(parser);
        name_help_topics(parser);
    }
    std::vector<std::string> args(argv + 1, argv + argc);
    // A first word that names a command is never rejected.
    if (only == nullptr) {
        if (auto status = reject_unknown_command(parser.commands(), args)) return *status;
    }
    const ParseOutcome outcome = parser.parse(argc, argv);
    if (outcome.exit_status) return *outcome.exit_status;
    if (outcome.failed) return usage_error(parser, args, outcome);
    for (const Command& sub : parser.selected()) {
        if (auto it = runners.find(sub.name()); it != runners.end()) return end(it->second(args));
    }
    return kExitUsage;
}
