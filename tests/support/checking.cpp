#include "support/checking.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace armlint::testing {

std::vector<const Diagnostic*> Checked::with_code(std::string_view code) const {
    std::vector<const Diagnostic*> out;
    for (const Diagnostic& d : diagnostics) {
        if (rule_info(d.rule).code == code) out.push_back(&d);
    }
    return out;
}

std::size_t Checked::count(Severity severity) const {
    return static_cast<std::size_t>(
        std::count_if(diagnostics.begin(), diagnostics.end(),
                      [&](const Diagnostic& d) { return d.severity == severity; }));
}

std::string Checked::describe() const {
    std::string out;
    for (const Diagnostic& d : diagnostics) {
        out += std::to_string(d.location.start.line) + ":" +
               std::to_string(d.location.start.column) + " " + std::string(rule_info(d.rule).code) +
               " " + d.pointer + " " + d.message + "\n";
    }
    return out;
}

CheckOptions options_for_examples(RuleId rule) {
    CheckOptions options;
    if (rule == RuleId::undefined_parameter) {
        options.asm_parameters_declared = true;
        options.asm_parameters = {"click_time", "cycle_length"};
    }
    return options;
}

Checked check_text(const std::string& json, CheckOptions options) {
    MemorySource source("test.json", json);
    Checked checked;
    checked.check = check_source(source, options);
    checked.diagnostics = take_in_file_order(checked.check.sink, checked.tally);
    locate(source, checked.diagnostics);
    return checked;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

Checked check_file(const std::string& path, CheckOptions options) {
    return check_text(read_file(path), options);
}

std::string source_dir() {
    return ARMLINT_SOURCE_DIR;
}

std::vector<std::string> json_files_in(const std::string& dir) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string golden_mismatch(const std::string& name, const std::string& actual) {
    const std::string path = source_dir() + "/tests/golden/" + name;
    if (const char* update = std::getenv("ARMLINT_UPDATE_GOLDEN"); update && *update == '1') {
        std::ofstream(path, std::ios::binary) << actual;
        return "";
    }
    if (!std::filesystem::exists(path)) return "missing golden file " + path;
    if (read_file(path) == actual) return "";
    return "golden " + name + " differs (ARMLINT_UPDATE_GOLDEN=1 to accept); got:\n" + actual;
}

}  // namespace armlint::testing
