#include "cli/render_io.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "armlint/check.hpp"
#include "armlint/report.hpp"
#include "armlint/utf8.hpp"
#include "cli/checked_armature.hpp"
#include "cli/commands.hpp"
#include "pack/input_path.hpp"
#include "render/markup.hpp"

namespace armlint::cli {

std::optional<Armature> load_checked_armature(const std::string& path, int& exit_status) {
    std::string open_error;
    auto source = open_input_path(path, kMaxPictureInput, open_error);
    if (!source) {
        print_error("cannot read " + path + ": " + open_error);
        exit_status = kExitUsage;
        return std::nullopt;
    }
    return checked_armature(*source, path, "drawing", "Forge would not play it, so it is not drawn",
                            exit_status);
}

std::string picture_format(const std::string& format, const std::string& output_path) {
    if (!format.empty()) return format;
    // The extension in any case: `-o Press.HTML` is a page too.
    std::string extension = std::filesystem::path(output_path).extension().string();
    for (char& c : extension)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".html" || extension == ".htm" ? "html" : "svg";
}

void add_picture_output_options(Command& cmd, std::string& format, std::string& output) {
    cmd.option("--format", format,
               "svg (the default) or html (the default when -o ends in .html or .htm, in "
               "any case)")
        .text("svg|html")
        .one_of({"svg", "html"});
    cmd.option("-o,--output", output,
               "Write to PATH instead of standard output (- is standard output)")
        .text("PATH");
}

int write_picture(const std::string& output_path, const std::string& text) {
    if (output_path.empty() || output_path == "-") {
        write_stdout(text);
        return kExitClean;
    }
    std::ofstream out(output_path, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
        print_error("cannot write " + output_path);
        return kExitUsage;
    }
    return kExitClean;
}

void print_note(const std::string& message) {
    std::fprintf(stderr, "note: %s\n", armlint::printable(message).c_str());
}

}  // namespace armlint::cli
