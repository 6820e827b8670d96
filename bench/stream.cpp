#include "stream.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "measure.hpp"

namespace armlint::bench {

namespace {

// Three joints, one looping clip of 24-sample rotations and translations: what a mod's
// animated block has, so that a step costs what it costs in a real file.
std::string sampled_armature() {
    std::string tracks;
    for (int j = 0; j < 3; ++j) {
        std::string angle, offset;
        for (int k = 0; k < 24; ++k) {
            angle += fmt::format("{}{}", k ? "," : "", (k * 15 + j * 7) % 360);
            offset += fmt::format("{}{:.3f}", k ? "," : "", std::sin(k * 0.3 + j) / 4);
        }
        tracks += fmt::format(
            R"({}"j{}": [{{"variable": "axis_y", "type": "uniform", "interpolation": "nearest",
  "samples": [1]}}, {{"variable": "angle", "type": "uniform", "interpolation": "linear",
  "samples": [{}]}}, {{"variable": "offset_y", "type": "uniform", "interpolation": "linear",
  "samples": [{}]}}])",
            j ? ", " : "", j, angle, offset);
    }
    return fmt::format(
        R"({{"joints": {{"j0": {{"0": [1]}}, "j1": {{"1": [1]}}, "j2": {{"2": [1]}}}},
  "clips": {{"spin": {{"loop": true, "joint_clips": {{{}}}, "events": {{"0.5": "half"}}}}}}}})",
        tracks);
}

// One clip of 200,000 samples per track: a wobbly linear offset and a stepping nearest scale.
std::string dense_armature(int samples) {
    std::string offset, scale;
    for (std::int64_t i = 0; i < samples; ++i) {
        const double wobble = static_cast<double>((i * 7919) % 1000) / 1000.0 * 0.3;
        offset += fmt::format("{}{:.4f}", i ? "," : "",
                              std::sin(static_cast<double>(i) * 0.01) * 2 + wobble);
        scale += fmt::format("{}{:.3f}", i ? "," : "",
                             1 + static_cast<double>((i * 104729) % 500) / 1000.0);
    }
    return fmt::format(R"({{"joints": {{"arm": {{"0": [1]}}}}, "clips": {{"long": {{"loop": true,
  "joint_clips": {{"arm": [{{"variable": "offset_x", "type": "uniform", "interpolation": "linear",
  "samples": [{}]}}, {{"variable": "scale", "type": "uniform", "interpolation": "nearest",
  "samples": [{}]}}]}}, "events": {{"0.25": "quarter", "0.5": "half"}}}}}}}})",
                       offset, scale);
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

double megabytes(long kb) {
    return static_cast<double>(kb) * 1024.0 / 1e6;
}

bool print_target(std::string_view name, const std::string& measured, std::string_view target,
                  bool pass) {
    fmt::print("  {:<44} {:>12} {:>10}   {}\n", name, measured, target, pass ? "PASS" : "FAIL");
    return pass;
}

}  // namespace

int run_stream_rows(const std::string& armlint, const std::string& dir, int runs) {
    std::filesystem::create_directories(dir);
    const std::string sampled = dir + "/sample.json", dense = dir + "/dense.json",
                      svg = dir + "/dense.svg";
    write_file(sampled, sampled_armature());
    write_file(dense, dense_armature(200'000));
    auto sample = [&](const char* steps) {
        return std::vector<std::string>{armlint, "sample", sampled, "--steps", steps};
    };
    ProcessResult million{1e300}, thousand{1e300}, head_million{1e300}, head_two{1e300};
    ProcessResult plot{1e300};
    auto keep = [](ProcessResult& best, const ProcessResult& p) {
        if (p.exit_code != 0) {
            fmt::print(stderr, "armlint_bench: a sample or plot run exited with {}\n", p.exit_code);
            std::exit(1);
        }
        best.seconds = std::min(best.seconds, p.seconds);
        best.max_rss_kb = std::max(best.max_rss_kb, p.max_rss_kb);
    };
    for (int r = 0; r < runs; ++r) {
        keep(million, run_process(sample("1000000"), dir));
        keep(thousand, run_process(sample("1000"), dir));
        keep(head_million, run_until_lines(sample("1000000"), dir, 2));
        keep(head_two, run_until_lines(sample("2"), dir, 2));
        keep(plot, run_process({armlint, "plot", dense, "-o", svg}, dir));
    }
    const double svg_mb = static_cast<double>(std::filesystem::file_size(svg)) / 1e6;
    fmt::print(
        "\nsample and plot on long inputs, best of {} runs (sample.json: 3 joints, 24 "
        "samples a track; dense.json: 2 tracks of 200,000 samples)\n",
        runs);
    fmt::print("  {:<42} {:>13} {:>9} {:>9} {:>10}\n", "measurement", "wall", "", "", "peak RSS");
    const auto row = [](std::string_view name, const ProcessResult& p, const std::string& extra) {
        fmt::print("  {:<42} {:>10.2f} ms {:>19} {:>7.1f} MB\n", name, p.seconds * 1e3, extra,
                   megabytes(p.max_rss_kb));
    };
    row("sample --steps 1000000 (whole process)", million, "");
    row("sample --steps 1000 (whole process)", thousand, "");
    row("sample --steps 1000000 | head -2", head_million, "");
    row("sample --steps 2 | head -2", head_two, "");
    row("plot dense.json -o dense.svg", plot, fmt::format("SVG {:.2f} MB", svg_mb));

    fmt::print("\n  {:<44} {:>12} {:>10}   result\n", "target", "measured", "target");
    int failed = 0;
    failed += !print_target("sample --steps 1000000 peak RSS",
                            fmt::format("{:.1f} MB", megabytes(million.max_rss_kb)), "<= 32 MB",
                            megabytes(million.max_rss_kb) <= 32);
    const double head_ratio = head_million.seconds / head_two.seconds;
    failed += !print_target("sample 10^6 steps | head -2 / 2 steps",
                            fmt::format("{:.2f}", head_ratio), "<= 3.00", head_ratio <= 3);
    failed += !print_target("plot of a 200,000-sample clip: SVG size",
                            fmt::format("{:.2f} MB", svg_mb), "<= 1 MB", svg_mb <= 1);
    fmt::print("  also: peak RSS at 10^6 steps / at 10^3 steps: {:.2f}\n",
               static_cast<double>(million.max_rss_kb) / static_cast<double>(thousand.max_rss_kb));
    return failed;
}

}  // namespace armlint::bench
