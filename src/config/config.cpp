#include "config/config.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "armlint/armature.hpp"
#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "config/toml_guard.hpp"

namespace armlint {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTopLevelKeys[] = {
    "select",  "ignore", "severity",         "fail-on", "max-warnings",  "include",
    "exclude", "rules",  "per-file-ignores", "forge",   "asm-parameters"};

class Reader {
  public:
    Reader(std::string path, Config& config, std::vector<ConfigError>& errors)
        : path_(std::move(path)), config_(config), errors_(errors) {}

    void read(const toml::table& root) {
        for (auto&& [key, node] : root)
            read_top_level(key, node);
    }

    void error(const toml::source_region& at, std::string message) {
        errors_.push_back({path_, at.begin.line, at.begin.column, std::move(message)});
    }

  private:
    void read_top_level(const toml::key& key, const toml::node& node) {
        const std::string_view name = key.str();
        config_.keys.emplace(name);
        if (name == "select") {
            config_.select = selectors(node, "select");
            config_.select_written = strings(node, name, false);
        } else if (name == "ignore") {
            config_.ignore = selectors(node, "ignore");
            config_.ignore_written = strings(node, name, false);
        } else if (name == "include" || name == "exclude") {
            (name == "include" ? config_.include : config_.exclude) = strings(node, name);
        } else if (name == "fail-on") {
            auto value = node.value<std::string>();
            if (value == "error" || value == "warning") {
                config_.fail_on = *value == "error" ? Severity::error : Severity::warning;
            } else {
                error(node.source(), "`fail-on` must be \"error\" or \"warning\"");
            }
        } else if (name == "severity") {
            auto value = node.value<std::string>();
            if (auto severity = value ? severity_from_name(*value) : std::nullopt) {
                config_.severity = severity;
            } else {
                error(node.source(), "`severity` must be \"error\", \"warning\" or \"info\"");
            }
        } else if (name == "max-warnings") {
            auto value = node.value<std::int64_t>();
            if (value && *value >= 0) {
                config_.max_warnings = static_cast<std::size_t>(*value);
            } else {
                error(node.source(), "`max-warnings` must be a non-negative integer");
            }
        } else if (name == "forge") {
            auto value = node.value<std::string>();
            if (value && forge_target_from_name(*value)) {
                config_.forge = *value;
            } else {
                error(node.source(),
                      "`forge` is a Minecraft version: \"1.10\", \"1.11\", \"1.11.2\", "
                      "\"1.12\" or \"1.12.2\"");
            }
        } else if (name == "asm-parameters") {
            config_.asm_parameters = strings(node, name);
        } else if (name == "rules") {
            read_rules(node);
        } else if (name == "per-file-ignores") {
            read_per_file_ignores(node);
        } else {
            std::string message = fmt::format("unknown key `{}` in the configuration", name);
            if (auto best = closest_name(name, kTopLevelKeys)) {
                message += fmt::format(" (did you mean `{}`?)", *best);
            }
            error(key.source(), message);
        }
    }

    // The strings of an array; with `report`, anything else is an error.
    std::vector<std::string> strings(const toml::node& node, std::string_view what,
                                     bool report = true) {
        std::vector<std::string> out;
        const toml::array* array = node.as_array();
        if (array == nullptr) {
            if (report) error(node.source(), fmt::format("`{}` must be an array of strings", what));
            return out;
        }
        for (const toml::node& element : *array) {
            if (auto s = element.value<std::string>()) {
                out.push_back(*s);
            } else if (report) {
                error(element.source(), fmt::format("`{}` must be an array of strings", what));
            }
        }
        return out;
    }

    std::vector<RuleId> selectors(const toml::node& node, std::string_view what) {
        std::vector<RuleId> out;
        const toml::array* array = node.as_array();
        if (array == nullptr) {
            error(node.source(), fmt::format("`{}` must be an array of rule codes", what));
            return out;
        }
        for (const toml::node& element : *array) {
            auto selector = element.value<std::string>();
            std::vector<RuleId> rules =
                selector ? rules_matching(*selector) : std::vector<RuleId>{};
            if (rules.empty()) {
                error(element.source(), selector ? fmt::format("unknown rule `{}`", *selector)
                                                 : "rule codes must be strings");
            }
            out.insert(out.end(), rules.begin(), rules.end());
        }
        return out;
    }

    void read_rules(const toml::node& node) {
        const toml::table* table = node.as_table();
        if (table == nullptr) return error(node.source(), "`rules` must be a table");
        for (auto&& [key, value] : *table) {
            const Rule* rule = find_rule(key.str());
            if (rule == nullptr) {
                error(key.source(), fmt::format("unknown rule `{}`", key.str()));
                continue;
            }
            auto level = value.value<std::string>();
            if (level == "off") {
                config_.rules.push_back({rule->id, std::nullopt});
            } else if (auto severity = level ? severity_from_name(*level) : std::nullopt) {
                config_.rules.push_back({rule->id, severity});
            } else {
                error(value.source(),
                      "a rule's level is \"error\", \"warning\", \"info\" or \"off\"");
            }
        }
    }

    void read_per_file_ignores(const toml::node& node) {
        const toml::table* table = node.as_table();
        if (table == nullptr) return error(node.source(), "`per-file-ignores` must be a table");
        for (auto&& [key, value] : *table) {
            config_.per_file_ignores.push_back(
                {std::string(key.str()), selectors(value, "per-file-ignores")});
        }
    }

    std::string path_;
    Config& config_;
    std::vector<ConfigError>& errors_;
};

}  // namespace

std::string ConfigError::format() const {
    // toml++'s descriptions quote the text they stopped at, which may be any character.
    return fmt::format("{}:{}:{}: error: {}", printable(path), line, column, printable(message));
}

ConfigSearch find_config(const fs::path& start) {
    ConfigSearch search;
    std::error_code ec;
    fs::path dir = fs::absolute(start, ec).lexically_normal();
    search.start = dir.string();
    // "/a/b/" (from ".") and its parent "/a/b" are one folder: look there once.
    if (!dir.has_filename() && dir.has_relative_path()) dir = dir.parent_path();
    while (!ec) {
        std::vector<fs::path> found;
        for (const char* name : {"armlint.toml", ".armlint.toml"}) {
            if (fs::is_regular_file(dir / name, ec)) found.push_back(dir / name);
        }
        if (found.size() == 2) {
            search.error = fmt::format(
                "both {} and {} exist; armlint reads one configuration per folder, so keep one",
                display_path(found[0].string()), display_path(found[1].string()));
            return search;
        }
        if (found.size() == 1) {
            search.path = found[0].string();
            return search;
        }
        if (fs::exists(dir / ".git", ec) || !dir.has_parent_path() || dir.parent_path() == dir) {
            break;
        }
        dir = dir.parent_path();
    }
    return search;
}

fs::path config_start(const std::vector<std::string>& paths, const std::string& stdin_filename) {
    std::optional<fs::path> common;
    for (const std::string& path : paths) {
        std::error_code ec;
        fs::path folder = path == "-" ? fs::path(stdin_filename).parent_path() : fs::path(path);
        if (path != "-" && !fs::is_directory(folder, ec)) folder = folder.parent_path();
        folder = fs::absolute(folder.empty() ? fs::path(".") : folder, ec).lexically_normal();
        if (!common) {
            common = folder;
            continue;
        }
        fs::path shared;
        for (auto a = common->begin(), b = folder.begin();
             a != common->end() && b != folder.end() && *a == *b; ++a, ++b) {
            shared /= *a;
        }
        common = shared;
    }
    std::error_code ec;
    return common ? *common : fs::absolute(".", ec).lexically_normal();
}

std::string repository_root(const std::string& start) {
    std::error_code ec;
    for (fs::path dir = fs::absolute(start, ec).lexically_normal(); !ec && !dir.empty();
         dir = dir.parent_path()) {
        if (fs::exists(dir / ".git", ec)) return dir.string();
        if (dir == dir.parent_path()) break;
    }
    return "";
}

std::string display_path(const std::string& path) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec).lexically_normal();
    const fs::path cwd = fs::current_path(ec);
    const fs::path relative = ec ? fs::path() : absolute.lexically_relative(cwd);
    return relative.empty() ? absolute.generic_string() : relative.generic_string();
}

bool load_config(const std::string& path, Config& config, std::vector<ConfigError>& errors) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    if (!file) {
        errors.push_back({display_path(path), 1, 1, "cannot read the file"});
        return false;
    }
    return parse_config(text.str(), path, config, errors);
}

bool parse_config(std::string_view text, const std::string& path, Config& config,
                  std::vector<ConfigError>& errors) {
    config.path = path;
    std::error_code ec;
    // Real (symbolic links resolved), as the paths of the checked files are (input_path.hpp).
    fs::path base = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) base = fs::absolute(path, ec).lexically_normal();
    config.base_dir = base.parent_path().string();
    const std::string shown = display_path(path);
    if (const auto hazard = find_toml_hazard(text)) {
        errors.push_back({shown, hazard->line, hazard->column, hazard->message});
        return false;
    }
    const std::size_t errors_before = errors.size();
    try {
        const toml::table root = toml::parse(text, path);
        Reader(shown, config, errors).read(root);
        // toml++ keeps a table's keys sorted by name, not by line: report in file order.
        std::stable_sort(errors.begin() + static_cast<std::ptrdiff_t>(errors_before), errors.end(),
                         [](const ConfigError& a, const ConfigError& b) {
                             return std::tie(a.line, a.column) < std::tie(b.line, b.column);
                         });
    } catch (const toml::parse_error& e) {
        errors.push_back(
            {shown, e.source().begin.line, e.source().begin.column, std::string(e.description())});
    }
    return errors.size() == errors_before;
}

}  // namespace armlint
