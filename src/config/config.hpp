// armlint.toml: finding it and reading it. Every mistake in it is reported with the config
// file's line:column, and armlint then exits 2.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/policy.hpp"

namespace armlint {

struct ConfigError {
    std::string path;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::string message;
    std::string format() const;  // path:line:col: error: message
};

// A rule turned off (severity empty) or given another severity by [rules].
struct RuleSetting {
    RuleId rule;
    std::optional<Severity> severity;
};

struct Config {
    std::string path;      // the file read
    std::string base_dir;  // its folder: the globs are relative to it
    std::optional<std::vector<RuleId>> select;
    std::vector<RuleId> ignore;
    std::vector<std::string> select_written, ignore_written;  // the selectors as in the file
    std::set<std::string, std::less<>> keys;                  // the top-level keys the file sets
    std::vector<RuleSetting> rules;
    std::vector<PerFileIgnore> per_file_ignores;
    std::vector<std::string> include;  // extra globs for the directory walk
    std::vector<std::string> exclude;
    std::optional<Severity> fail_on;
    std::optional<Severity> severity;  // the lowest severity reported
    std::optional<std::size_t> max_warnings;
    std::string forge = "1.12.2";  // the Minecraft version whose Forge the files are for
    // The ASM parameters the mod's code supplies (`#click_time`, ...); set: undefined others are
    // errors (A712) instead of one info per file (A711).
    std::optional<std::vector<std::string>> asm_parameters;
};

struct ConfigSearch {
    std::optional<std::string> path;  // the file found (absolute)
    std::string error;                // both armlint.toml and .armlint.toml in one folder
    std::string start;                // the folder the search started from (absolute)
};

// The nearest armlint.toml or .armlint.toml from `start` upwards, stopping at the repository
// root (the first folder holding .git) or the filesystem root.
ConfigSearch find_config(const std::filesystem::path& start);

// Where a run looks for its configuration: the folder that all the checked paths share (a
// directory itself, a file its folder; `-` the folder of --stdin-filename, or the current one).
// One configuration per run, so that every file of it is checked the same way.
std::filesystem::path config_start(const std::vector<std::string>& paths,
                                   const std::string& stdin_filename);

// Reads `path`; on mistakes fills `errors` (all of them, not just the first) and returns false.
bool load_config(const std::string& path, Config& config, std::vector<ConfigError>& errors);
// load_config on text already read; `path` is what the messages name.
bool parse_config(std::string_view text, const std::string& path, Config& config,
                  std::vector<ConfigError>& errors);

// The root of the git repository holding `start` (the nearest folder upwards with a `.git`
// folder or file), absolute; empty outside any repository.
std::string repository_root(const std::string& start);

// `path` for messages: relative to the current directory, lexically normal (no `/./`).
std::string display_path(const std::string& path);

}  // namespace armlint
