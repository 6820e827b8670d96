// The real `armlint check` pipeline (discovery, checking, the pack index and the cross-file
// rules, the reports) on a small pack made from the input, in a temporary folder:
//   - bytes that start like a zip (`PK`) are a mod's jar, read in place by the archive reader;
//   - other bytes are split at NUL bytes into the files of pack_layout.hpp (armatures, their
//     models, a parent model, an ASM).
// No crash, no UB, and every format renders the reports as valid UTF-8 (JSON formats as JSON).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "invariants.hpp"
#include "pack/pipeline.hpp"
#include "pack_layout.hpp"

namespace {

namespace fs = std::filesystem;

// The folder the packs are written in, one per process, removed when the fuzzer exits.
class PackRoot {
  public:
    PackRoot()
        : path_(fs::temp_directory_path() / ("armlint-fuzz-pack-" + std::to_string(getpid()))) {
        fs::create_directories(path_);
    }
    ~PackRoot() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

const fs::path& pack_root() {
    static const PackRoot root;
    return root.path();
}

void write_file(const fs::path& path, std::string_view bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<long>(bytes.size()));
}

// Writes the pack the input describes below the (emptied) root; returns the path to check.
std::string write_pack(std::string_view bytes) {
    const fs::path& root = pack_root();
    fs::remove_all(root / "assets");
    fs::remove(root / "mod.jar");
    if (bytes.starts_with("PK")) {
        write_file(root / "mod.jar", bytes);
        return (root / "mod.jar").string();
    }
    armlint::fuzz::for_each_pack_file(bytes, [&](std::string_view path, std::string_view text) {
        write_file(root / path, text);
    });
    return root.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace armlint;
    RunOptions options;
    options.paths = {write_pack(std::string_view(reinterpret_cast<const char*>(data), size))};
    options.discovery.base_dir = pack_root().string();
    options.discovery.use_ignores = false;
    options.discovery.max_file_size = 1 << 20;
    options.jobs = 1;
    const RunResult result = run_check(options);
    fuzz::require_renderable(result.reports);
    return 0;
}
