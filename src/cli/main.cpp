#include <cstdio>
#include <map>

#include "armlint/version.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
    using namespace armlint::cli;
    CLI::App app{"armlint: validate, lint and dry-run Minecraft Forge armature files", "armlint"};
    app.set_version_flag("--version", "armlint " + std::string(armlint::kVersion));
    app.require_subcommand(1);
    std::map<const CLI::App*, Runner> runners;
    auto add = [&](Runner (*make)(CLI::App&)) {
        const std::size_t before = app.get_subcommands({}).size();
        Runner run = make(app);
        runners[app.get_subcommands({}).at(before)] = std::move(run);
    };
    add(add_check_command);
    add(add_rules_command);
    add(add_explain_command);
    add(add_sample_command);
    add(add_schema_command);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);  // prints the message; CLI11's own exit codes must not leak out
        return kExitUsage;
    }
    for (const CLI::App* sub : app.get_subcommands()) {
        if (auto it = runners.find(sub); it != runners.end()) return it->second();
    }
    return kExitUsage;
}
