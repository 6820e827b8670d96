#include "support/temp_pack.hpp"

#include <unistd.h>

#include <fstream>

namespace armlint::testing {

TempPack::TempPack(const std::string& name)
    : root_(std::filesystem::temp_directory_path() /
            ("armlint-" + std::to_string(::getpid()) + "-" + name)) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
}

TempPack::~TempPack() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
}

std::string TempPack::write(const std::string& relative_path, const std::string& text) const {
    const std::filesystem::path file = root_ / relative_path;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
}

std::string TempPack::path(const std::string& relative_path) const {
    return (root_ / relative_path).string();
}

std::size_t count_of(const std::string& text, const std::string& needle) {
    std::size_t count = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos;
         at = text.find(needle, at + needle.size())) {
        ++count;
    }
    return count;
}

}  // namespace armlint::testing
