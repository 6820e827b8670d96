// armlint.toml: finding it and reading it. Every mistake in it is reported with the config
// file's line:column, and armlint then exits 2.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "armlint/policy.hpp"

namespace armlint::cli {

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
    std::vector<RuleSetting> rules;
    std::vector<PerFileIgnore> per_file_ignores;
    std::vector<std::string> include;  // extra globs for the directory walk
    std::vector<std::string> exclude;
    std::optional<Severity> fail_on;
    std::optional<std::size_t> max_warnings;
    std::string forge = "1.12.2";  // the Minecraft version whose Forge the files are for
};

// The nearest armlint.toml or .armlint.toml from `start` upwards, stopping at the repository
// root (the first folder holding .git) or the filesystem root.
std::optional<std::string> find_config(const std::string& start);

// Reads `path`; on mistakes fills `errors` (all of them, not just the first) and returns false.
bool load_config(const std::string& path, Config& config, std::vector<ConfigError>& errors);

}  // namespace armlint::cli
