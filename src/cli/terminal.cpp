#include "cli/terminal.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <string_view>

namespace armlint::cli {

namespace {

std::string_view variable(const char* name) {
    const char* value = std::getenv(name);
    return value == nullptr ? std::string_view() : std::string_view(value);
}

// FORCE_COLOR=0 and FORCE_COLOR=false turn colour off in the tools that started the convention
// (Node's), so they do not force it here either.
bool forced(const char* name) {
    const std::string_view value = variable(name);
    return !value.empty() && value != "0" && value != "false";
}

}  // namespace

bool use_color(const std::string& choice, int fd) {
    if (choice == "always") return true;
    if (choice == "never") return false;
    if (forced("FORCE_COLOR") || forced("CLICOLOR_FORCE")) return true;
    if (!variable("NO_COLOR").empty()) return false;
    if (variable("TERM") == "dumb") return false;
    return isatty(fd) != 0;
}

std::size_t terminal_width(int fd) {
    const std::string_view columns = variable("COLUMNS");
    std::size_t width = 0;
    const auto [end, error] =
        std::from_chars(columns.data(), columns.data() + columns.size(), width);
    if (error == std::errc() && end == columns.data() + columns.size() && width > 0) return width;
    winsize size{};
    if (ioctl(fd, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 100;
}

}  // namespace armlint::cli
