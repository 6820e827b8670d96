// `armlint check [PATH...]`: check files and directories, print diagnostics, gate with the exit
// status.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "armlint/check.hpp"
#include "armlint/report.hpp"
#include "cli/commands.hpp"
#include "cli/discover.hpp"

namespace armlint::cli {

namespace {

struct CheckSettings {
    std::vector<std::string> paths;
    std::string format = "text";
    std::string color = "auto";
    std::string stdin_filename = "<stdin>";
    bool quiet = false;
};

bool use_color(const std::string& choice) {
    if (choice == "always") return true;
    if (choice == "never") return false;
    const char* no_color = std::getenv("NO_COLOR");
    return isatty(STDOUT_FILENO) && (no_color == nullptr || *no_color == '\0');
}

FileReport check_input(const Input& input) {
    FileReport report;
    report.path = input.display;
    std::unique_ptr<Source> source;
    if (input.is_stdin) {
        source = read_stream(stdin, input.display);
    } else {
        std::string error;
        source = FileSource::open(input.display, error);
        if (!source) {
            report.unreadable = true;
            report.read_error = error;
            return report;
        }
    }
    CheckResult result = check_source(*source, CheckOptions{});
    if (auto* file = dynamic_cast<FileSource*>(source.get()); file && file->failed()) {
        report.unreadable = true;
        report.read_error = file->error();
        return report;
    }
    locate(*source, result.diagnostics);
    report.diagnostics = std::move(result.diagnostics);
    report.dropped = result.dropped;
    return report;
}

int run_check(const CheckSettings& settings) {
    std::vector<std::string> paths = settings.paths;
    if (paths.empty()) paths.push_back(".");
    const Discovery found = discover(paths, settings.stdin_filename);
    std::vector<FileReport> reports;
    for (const Unreadable& u : found.unreadable) {
        FileReport r;
        r.path = u.display;
        r.unreadable = true;
        r.read_error = u.reason;
        reports.push_back(std::move(r));
    }
    for (const Input& input : found.inputs)
        reports.push_back(check_input(input));
    if (settings.format == "json") {
        write_stdout(render_json(reports));
    } else {
        write_stdout(render_text(reports, {use_color(settings.color), settings.quiet}));
    }
    const Summary summary = summarize(reports);
    if (summary.unreadable > 0) return kExitUsage;
    return summary.errors > 0 ? kExitErrors : kExitClean;
}

}  // namespace

void write_stdout(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
}

Runner add_check_command(CLI::App& app) {
    auto settings = std::make_shared<CheckSettings>();
    CLI::App* cmd = app.add_subcommand("check",
                                       "Check armature files against the grammar and "
                                       "what Forge 1.12.2 does with them");
    cmd->add_option("paths", settings->paths,
                    "Files, directories (every *.json below an `armatures` folder) or - for "
                    "standard input; default: the current directory");
    cmd->add_option("--format", settings->format, "Output format")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    cmd->add_option("--color", settings->color, "Colour the text output")
        ->check(CLI::IsMember({"auto", "always", "never"}))
        ->capture_default_str();
    cmd->add_option("--stdin-filename", settings->stdin_filename,
                    "The name to use for standard input in messages");
    cmd->add_flag("-q,--quiet", settings->quiet, "Print only the diagnostics, no summary");
    return [settings] { return run_check(*settings); };
}

}  // namespace armlint::cli
