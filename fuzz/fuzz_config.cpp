// armlint.toml parsing on arbitrary bytes: no crash and no UB; every message about the file is
// printable as it is (stderr is a stranger's CI log: valid UTF-8, no control characters); and
// every glob the file gives is matched in bounded time against ordinary and deep paths.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "armlint/glob.hpp"
#include "armlint/utf8.hpp"
#include "config/config.hpp"
#include "invariants.hpp"

namespace {

void match_globs(const armlint::Config& config) {
    static const std::string kDeep = [] {
        std::string path;
        for (int i = 0; i < 24; ++i)
            path += "aaaa/";
        return path + "armatures/a.json";
    }();
    const std::string_view paths[] = {"assets/m/armatures/block/door.json", "a.json", kDeep};
    std::vector<std::string_view> globs(config.include.begin(), config.include.end());
    globs.insert(globs.end(), config.exclude.begin(), config.exclude.end());
    for (const armlint::PerFileIgnore& p : config.per_file_ignores)
        globs.push_back(p.glob);
    for (std::string_view glob : globs) {
        for (std::string_view path : paths)
            armlint::glob_match(glob, path);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace armlint;
    Config config;
    std::vector<ConfigError> errors;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const bool ok = parse_config(text, "armlint.toml", config, errors);
    fuzz::require(ok == errors.empty(), "parse_config's answer disagrees with its errors");
    for (const ConfigError& e : errors) {
        const std::string line = e.format();
        fuzz::require(!e.message.empty(), "a configuration error without a message");
        fuzz::require(printable(line) == line, "a configuration error is not printable: " + line);
    }
    if (ok) match_globs(config);
    return 0;
}
