#include <cstdio>
#include <cstdlib>
#include <map>

#include "armlint/version.hpp"
#include "cli/commands.hpp"
#include "cli/usage.hpp"

namespace {

using namespace armlint::cli;

// CLI11's message, and for extra arguments what the user probably meant.
int usage_error(const CLI::App& app, const std::vector<std::string>& args,
                const CLI::ParseError& e) {
    std::string message = e.what();
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
        for (const CLI::App* sub : app.get_subcommands()) {
            message += extras_hint(*sub, args, sub->remaining());
        }
    }
    std::fprintf(stderr, "armlint: %s\n", message.c_str());
    const auto commands = app.get_subcommands();
    const std::string command = commands.empty() ? "" : " " + commands.front()->get_name();
    std::fprintf(stderr, "Run 'armlint help%s' for more information.\n", command.c_str());
    return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
    // libzip converts every jar entry's DOS time with mktime(), and glibc re-reads
    // /etc/localtime (a stat under a process-wide lock) on each call while TZ is unset. Naming
    // the same file keeps the same local time and lets the threads read jars without that
    // lock. Done first, before any thread exists (setenv is not thread-safe).
    if (std::getenv("TZ") == nullptr) setenv("TZ", ":/etc/localtime", 0);
    CLI::App app{"armlint: " + std::string(kSummary), "armlint"};
    app.set_version_flag("--version", "armlint " + std::string(armlint::kVersion));
    app.require_subcommand(1);
    std::map<const CLI::App*, Runner> runners;
    auto add = [&](Runner run) { runners[app.get_subcommands({}).back()] = std::move(run); };
    add(add_check_command(app));
    add(add_sample_command(app));
    add(add_rules_command(app));
    add(add_explain_command(app));
    add(add_schema_command(app));
    add(add_plot_command(app));
    add(add_preview_command(app));
    add(add_help_command(app));
    add(add_man_command(app));
    add(add_completion_command(app));
    add(add_lsp_command(app));
    name_help_topics(app);
    std::vector<std::string> args(argv + 1, argv + argc);
    if (auto status = reject_unknown_command(app, args)) return *status;
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return usage_error(app, args, e);  // CLI11's own exit codes must not leak out
    }
    for (const CLI::App* sub : app.get_subcommands()) {
        if (auto it = runners.find(sub); it != runners.end()) return it->second(args);
    }
    return kExitUsage;
}
