// Paths as the repository sees them, for the formats that CI services resolve against the
// repository root (SARIF's %SRCROOT%, the Actions runner's workspace). Lexical only: the CLI
// found the root and the working directory.
#include <filesystem>

#include "armlint/report.hpp"

namespace armlint {

namespace fs = std::filesystem;

std::optional<std::string> path_in_repository(const std::string& path,
                                              const ReportOptions& options) {
    if (options.repository_root.empty()) return std::nullopt;
    fs::path absolute(path);
    if (absolute.is_relative()) absolute = fs::path(options.working_directory) / absolute;
    const fs::path relative =
        absolute.lexically_normal().lexically_relative(fs::path(options.repository_root));
    if (relative.empty() || *relative.begin() == "..") return std::nullopt;
    return relative.generic_string();
}

std::string repository_path(const std::string& path, const ReportOptions& options) {
    return path_in_repository(path, options).value_or(path);
}

}  // namespace armlint
