// A throw-away folder of files for end-to-end tests of the picture commands (removed by the
// destructor).
#pragma once

#include <filesystem>
#include <string>

namespace armlint::testing {

class TempPack {
  public:
    explicit TempPack(const std::string& name);
    ~TempPack();
    TempPack(const TempPack&) = delete;
    TempPack& operator=(const TempPack&) = delete;

    // Writes `text` at `relative_path` below the folder, creating folders; returns the path.
    std::string write(const std::string& relative_path, const std::string& text) const;
    std::string path(const std::string& relative_path) const;

  private:
    std::filesystem::path root_;
};

// How often `needle` occurs in `text`.
std::size_t count_of(const std::string& text, const std::string& needle);

}  // namespace armlint::testing
