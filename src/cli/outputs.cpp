#include "cli/outputs.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <set>

#include "armlint/suggest.hpp"
#include "cli/fix_files.hpp"

namespace armlint::cli {

namespace fs = std::filesystem;

namespace {

std::vector<std::string_view> names() {
    std::vector<std::string_view> out;
    for (const OutputFormat& f : output_formats())
        out.push_back(f.name);
    return out;
}

// The mode a new file gets from open(2): 0666 less the umask (mkstemp makes it 0600).
mode_t new_file_mode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

}  // namespace

std::string format_names() {
    std::string out;
    const auto all = names();
    for (std::size_t i = 0; i < all.size(); ++i) {
        out += i == 0 ? "" : i + 1 == all.size() ? " or " : ", ";
        out += all[i];
    }
    return out;
}

std::string check_format_value(const std::string& value) {
    const std::string name = value.substr(0, value.find('='));
    if (find_output_format(name) != nullptr) {
        if (name.size() + 1 == value.size()) return "`" + value + "`: the path after `=` is empty";
        return "";
    }
    const auto all = names();
    return "unknown format `" + name + "`; " + did_you_mean(name, all, "the formats are ");
}

bool parse_outputs(const std::vector<std::string>& values, std::vector<OutputTarget>& targets,
                   std::string& error) {
    targets.clear();
    if (values.empty()) targets.push_back({find_output_format("text"), ""});
    std::set<std::string> files;
    const OutputFormat* to_stdout = nullptr;
    for (const std::string& value : values) {
        const std::size_t equals = value.find('=');
        OutputTarget target{find_output_format(value.substr(0, equals)),
                            equals == std::string::npos ? "" : value.substr(equals + 1)};
        if (target.path.empty() && to_stdout != nullptr) {
            error = "--format " + std::string(to_stdout->name) + " and --format " +
                    std::string(target.format->name) +
                    " both go to standard output; give one of them a file: --format " +
                    std::string(target.format->name) + "=PATH";
            return false;
        }
        if (!target.path.empty() &&
            !files.insert(fs::absolute(target.path).lexically_normal().string()).second) {
            error = "two --format options write " + target.path;
            return false;
        }
        if (target.path.empty()) to_stdout = target.format;
        targets.push_back(target);
    }
    return true;
}

bool write_atomically(const std::string& path, const std::string& text, std::string& error) {
    return fix::write_new_file(path, text, new_file_mode(), error, replace_options());
}

}  // namespace armlint::cli
