// `armlint check`: what the command line says (CheckSettings), and what the run does once the
// configuration file is read and merged with it (RunSettings; --show-settings prints it).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "armlint/grammar.hpp"
#include "armlint/policy.hpp"
#include "cli/gates.hpp"
#include "cli/outputs.hpp"
#include "config/config.hpp"

namespace armlint {
struct RunOptions;
}

namespace armlint::cli {

struct CheckSettings {
    std::vector<std::string> paths;
    std::vector<std::string> formats;  // FORMAT or FORMAT=PATH, in order
    std::string color = "auto";
    std::string stdin_filename = "<stdin>";
    bool quiet = false;
    unsigned jobs = 0;  // 0: one per core
    std::string config_path;
    bool no_config = false;
    std::vector<std::string> select;
    std::vector<std::string> ignore;
    std::string severity;  // empty: the configuration's, else warning
    std::string fail_on;
    std::optional<long long> max_warnings;  // checked >= 0 by CLI11
    bool exit_zero = false;
    bool statistics = false;
    bool no_ignore = false;
    bool force_exclude = false;
    bool show_settings = false;
    std::vector<std::string> asset_folders;  // --assets
    std::string forge;                       // empty: the configuration's
    std::uint64_t max_file_size = 64ull << 20;
    bool fix = false;           // --fix: rewrite files with their fixes
    bool diff = false;          // --diff: print what --fix would change, change nothing
    bool unsafe_fixes = false;  // --unsafe-fixes: unsafe fixes too
    std::size_t max_depth = kDefaultMaxDepth;
    // The options given on the command line, by their long name ("--severity"; "PATH" for
    // paths): --show-settings says which settings came from there.
    std::set<std::string, std::less<>> given;
};

struct RunSettings {
    std::vector<std::string> paths;  // default: the current directory
    Config config;                   // empty when no file was read
    std::string config_note;         // which file was read, or why none was
    Policy policy;
    Gates gates;
    Severity severity = Severity::warning;  // asked for; policy.lowest_shown may be lower
    std::vector<OutputTarget> outputs;
    // Per rule (by RuleId), what turned it off or set its severity ("--ignore", "[rules] in
    // armlint.toml"); empty: the default.
    std::vector<std::string> rule_origins;
};

// Reads the configuration the settings ask for (or the nearest one) and merges the command line
// over it. False when something is wrong; the reasons are printed.
bool resolve(const CheckSettings& settings, RunSettings& run);

// The pipeline's options for a run with these settings: discovery, the policy of each file,
// the packs (`stdin_bytes`: standard input's, when `-` is a path). `armlint lsp` shares it.
RunOptions run_options(const CheckSettings& settings, const RunSettings& run,
                       const std::string* stdin_bytes);

// --show-settings: the configuration file and every resolved setting, as TOML-like lines.
std::string describe_settings(const CheckSettings& settings, const RunSettings& run);

}  // namespace armlint::cli
