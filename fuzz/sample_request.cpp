#include "sample_request.hpp"

#include "armlint/java_numbers.hpp"

namespace armlint::fuzz {

namespace {

// Calls `each` with every piece of `text` between `separator`s.
template <typename Each>
void for_each_piece(std::string_view text, char separator, Each each) {
    while (true) {
        const std::size_t at = text.find(separator);
        each(text.substr(0, at));
        if (at == std::string_view::npos) return;
        text.remove_prefix(at + 1);
    }
}

void read_times(std::string_view text, SampleRequest& request) {
    for_each_piece(text, ',', [&](std::string_view piece) {
        const auto t = java_parse_float(piece);
        if (t && request.times.size() < kMaxTimes) request.times.push_back(*t);
    });
}

void read_windows(std::string_view text, SampleRequest& request) {
    for_each_piece(text, ',', [&](std::string_view piece) {
        const std::size_t colon = piece.find(':');
        if (colon == std::string_view::npos) return;
        const auto from = java_parse_float(piece.substr(0, colon));
        const auto to = java_parse_float(piece.substr(colon + 1));
        if (from && to && request.poll_windows.size() < kMaxWindows) {
            request.poll_windows.push_back({*from, *to});
        }
    });
}

}  // namespace

SampleInput split_sample_input(std::string_view bytes) {
    SampleInput input;
    const std::size_t newline = bytes.find('\n');
    const std::string_view line = bytes.substr(0, newline);
    input.file = newline == std::string_view::npos ? std::string_view() : bytes.substr(newline + 1);
    int section = 0;
    for_each_piece(line, ';', [&](std::string_view piece) {
        if (section == 0) read_times(piece, input.request);
        if (section == 1) read_windows(piece, input.request);
        if (section == 2) {
            input.request.with_matrix = piece.find('m') != std::string_view::npos;
            input.request.with_elements = piece.find('e') != std::string_view::npos;
            input.first_clip_only = piece.find('c') != std::string_view::npos;
        }
        ++section;
    });
    return input;
}

}  // namespace armlint::fuzz
