// End-to-end tests of `armlint plot` through the real binary.
#include <gtest/gtest.h>

#include <regex>
#include <tuple>

#include "armlint/utf8.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/temp_pack.hpp"

namespace armlint {
namespace {

using testing::count_of;
using testing::run_armlint;

const std::string kPress = "samples/pack/assets/armlint_demo/armatures/block/press.json";

TEST(PlotCli, EveryClipHasItsCurvesSamplesAndEvents) {
    const auto run = run_armlint({"plot", "samples/good/piston.json"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.out.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    // One curve per clip for head's offset_y (extend and retract).
    EXPECT_EQ(count_of(run.out, R"(data-joint="head" data-variable="offset_y" )"
                                R"(data-interpolation="linear")"),
              2u);
    EXPECT_EQ(count_of(run.out, R"(<path class="curve" data-clip="extend")"), 3u);
    EXPECT_NE(run.out.find(R"(<g class="event" data-event="extended" data-time="0.95">)"),
              std::string::npos);
    // extend's head: samples [0, 0.5, 1] at t = 0 and 0.5; the last one (t = 1) is only
    // approached, and t = 1 itself shows sample 0.
    EXPECT_NE(run.out.find(R"(data-joint="head" data-variable="offset_y" data-sample="1" )"
                           R"(data-t="0.5" data-value="0.5")"),
              std::string::npos);
    EXPECT_EQ(run.out.find(R"(data-joint="head" data-variable="offset_y" data-sample="2")"),
              std::string::npos);
    EXPECT_NE(run.out.find(R"(class="at-one" data-joint="head" data-variable="offset_y" )"
                           R"(data-value="0")"),
              std::string::npos);
    EXPECT_NE(run.out.find(R"(class="approached")"), std::string::npos);
}

// The x of each point of a path's d, in order, with whether it starts a new run (M).
std::vector<std::pair<double, double>> path_points(const std::string& d) {
    std::vector<std::pair<double, double>> points;
    const std::regex point(R"([ML](-?[0-9.]+) (-?[0-9.]+))");
    for (auto it = std::sregex_iterator(d.begin(), d.end(), point); it != std::sregex_iterator();
         ++it) {
        points.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    }
    return points;
}

std::string curve_d(const std::string& svg, const std::string& joint, const std::string& variable) {
    const std::regex curve("data-joint=\"" + joint + "\" data-variable=\"" + variable +
                           "\"[^>]* d=\"([^\"]*)\"");
    std::smatch match;
    return std::regex_search(svg, match, curve) ? match[1].str() : "";
}

TEST(PlotCli, NearestIsDrawnAsStepsWithRisers) {
    const auto run = run_armlint({"plot", kPress, "--clip", "work", "--joint", "gauge"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto points = path_points(curve_d(run.out, "gauge", "scale"));
    ASSERT_GT(points.size(), 4u);
    // scale [1, 1.2, 1.4, 1.2] looping: four jumps, at t = 1/8, 3/8, 5/8 and 7/8, each a
    // vertical riser (the same x, another y); flat in between.
    int risers = 0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const bool same_x = std::abs(points[i].first - points[i - 1].first) < 0.02;
        if (same_x && points[i].second != points[i - 1].second) ++risers;
        if (!same_x) {
            EXPECT_EQ(points[i].second, points[i - 1].second) << i;
        }
    }
    EXPECT_EQ(risers, 4);
    EXPECT_EQ(run.out.find(R"(data-joint="piston")"), std::string::npos);  // --joint filters
    EXPECT_EQ(run.out.find(R"(data-clip="open")"), std::string::npos);     // --clip filters
    EXPECT_NE(run.out.find(R"(data-event="piston_out" data-time="0.25")"), std::string::npos);
}

// The value-axis tick labels of a chart, from the bottom up.
std::vector<double> value_ticks(const std::string& chart) {
    std::vector<double> ticks;
    const std::regex tick(
        R"re(<text class="tick" x="[0-9.]+" y="[0-9.]+" text-anchor="end">(-?[0-9.]+)</text>)re");
    for (auto it = std::sregex_iterator(chart.begin(), chart.end(), tick);
         it != std::sregex_iterator(); ++it) {
        ticks.push_back(std::stod((*it)[1]));
    }
    return ticks;
}

// One chart of a plot: from its title ("lid · translation") to the next chart's.
std::string chart_of(const std::string& svg, const std::string& title) {
    const std::size_t at = svg.find(">" + title + "</text>");
    if (at == std::string::npos) return "";
    const std::size_t next = svg.find(R"(<text class="chart-title")", at);
    return svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

// A constant (one sample, or equal samples: Forge still interpolates, with float rounding) is a
// flat line in a band around its value, not rounding noise zoomed to fill the chart; a curve
// that varies by a hair gets an axis no narrower than the minimum span.
TEST(PlotCli, AConstantIsAFlatLineNotZoomedNoise) {
    const testing::TempPack dir("plot-constant");
    const std::string file = dir.write("a.json", R"({
  "joints": {"lid": {"0": [1]}, "hair": {"1": [1]}},
  "clips": {"hold": {"loop": true, "joint_clips": {
    "lid": [{"variable": "offset_z", "type": "uniform", "interpolation": "linear",
             "samples": [-0.4375]},
            {"variable": "angle", "type": "uniform", "interpolation": "linear",
             "samples": [33.3, 33.3, 33.3]}],
    "hair": [{"variable": "offset_x", "type": "uniform", "interpolation": "linear",
              "samples": [0.3, 0.3001]}]},
    "events": {}}}
})");
    const auto run = run_armlint({"plot", file});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const auto& [title, joint, variable, value] :
         {std::tuple{"lid · translation", "lid", "offset_z", -0.4375},
          std::tuple{"lid · angle (degrees)", "lid", "angle", 33.3},
          std::tuple{"hair · translation", "hair", "offset_x", 0.30005}}) {
        const std::string chart = chart_of(run.out, title);
        ASSERT_FALSE(chart.empty()) << title;
        const std::vector<double> ticks = value_ticks(chart);
        ASSERT_GE(ticks.size(), 2u) << title;
        EXPECT_LE(ticks.size(), 7u) << title;
        EXPECT_GE(ticks.back() - ticks.front(), 0.05) << title;  // no axis of float steps
        EXPECT_LT(ticks.front(), value) << title;                // the value is inside the axis
        EXPECT_GT(ticks.back(), value) << title;
        // Distinct labels: none is printed too short for its step.
        for (std::size_t i = 1; i < ticks.size(); ++i)
            EXPECT_GT(ticks[i], ticks[i - 1]) << title << " " << i;
        if (std::string(variable) == "offset_x") continue;  // the one that varies
        // One flat line, inside the plot area, away from its frame.
        std::smatch plot;
        ASSERT_TRUE(std::regex_search(
            chart, plot, std::regex(R"re(<rect class="plot" x="[0-9.]+" y="([0-9.]+)")re")));
        const double top = std::stod(plot[1]);
        const auto points = path_points(curve_d(chart, joint, variable));
        ASSERT_GT(points.size(), 2u) << title;
        for (const auto& point : points)
            EXPECT_EQ(point.second, points.front().second) << title;
        EXPECT_GT(points.front().second, top + 10) << title;
        EXPECT_LT(points.front().second, top + 70) << title;
    }
}

TEST(PlotCli, UnknownNamesAreUsageErrors) {
    const auto clip = run_armlint({"plot", kPress, "--clip", "shut"});
    EXPECT_EQ(clip.exit_code, 2);
    EXPECT_NE(clip.err.find("no clip `shut`"), std::string::npos) << clip.err;
    EXPECT_NE(clip.err.find("open, work"), std::string::npos) << clip.err;
    const auto joint = run_armlint({"plot", kPress, "--joint", "hinge"});
    EXPECT_EQ(joint.exit_code, 2);
    EXPECT_NE(joint.err.find("gauge, lid, piston"), std::string::npos) << joint.err;
    EXPECT_EQ(run_armlint({"plot", "no/such/file.json"}).exit_code, 2);
    EXPECT_EQ(run_armlint({"plot", kPress, "--format", "png"}).exit_code, 2);
}

TEST(PlotCli, FilesWithErrorsAreRefused) {
    const auto run = run_armlint({"plot", "samples/bad/unknown-variable.json"});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_TRUE(run.out.empty());
    EXPECT_NE(run.err.find("V401"), std::string::npos) << run.err;
}

TEST(PlotCli, HtmlPageIsOfflineAndHasEveryClip) {
    const testing::TempPack dir("plot-html");
    const std::string page = dir.path("press.html");
    const auto run = run_armlint({"plot", kPress, "-o", page});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(run.out.empty());
    const std::string html = testing::read_file(page);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find(R"(<svg xmlns="http://www.w3.org/2000/svg" class="armlint-plot")"),
              std::string::npos);
    EXPECT_NE(html.find(R"(data-clip="open")"), std::string::npos);
    EXPECT_NE(html.find(R"(data-clip="work")"), std::string::npos);
    EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
    // Nothing to fetch: the only URL is the SVG namespace.
    EXPECT_EQ(count_of(html, "http:"), count_of(html, "http://www.w3.org/2000/svg"));
    EXPECT_EQ(count_of(html, "https:"), 0u);
    EXPECT_EQ(html.find("src="), std::string::npos);
}

TEST(PlotCli, UserTextIsEscapedAndPrintable) {
    const testing::TempPack dir("plot-escape");
    const std::string file = dir.write("a.json", R"({
  "joints": {"<j&\"'>": {"0": [1]}},
  "clips": {"c<1>": {"loop": true,
    "joint_clips": {"<j&\"'>": [{"variable": "offset_x", "type": "uniform",
      "interpolation": "linear", "samples": [0, 1]}]},
    "events": {"0.5": "\u0001<b>\u0085 )"
                                                 "\xFF"
                                                 R"(&"}}}
})");
    const auto run = run_armlint({"plot", file});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(is_valid_utf8(run.out));
    for (char c : run.out) {
        EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\n') << int(c);
    }
    EXPECT_NE(run.out.find(R"(data-joint="&lt;j&amp;&quot;&#39;&gt;" data-variable="offset_x")"),
              std::string::npos);
    EXPECT_NE(run.out.find(R"(data-clip="c&lt;1&gt;")"), std::string::npos);
    EXPECT_NE(run.out.find(R"(data-event="\x01&lt;b&gt;\u0085 )"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find("<b>"), std::string::npos);
}

// An event no poll fires (A718: exactly 1 in a clip that does not loop) is drawn as never
// firing; the same event in a looping clip fires through the wrap and is drawn as usual.
TEST(PlotCli, EventsThatNeverFireAreMarked) {
    const testing::TempPack dir("plot-never");
    const std::string file = dir.write("a.json", R"({
  "joints": {"j": {"0": [1]}},
  "clips": {
    "shut": {"loop": false, "joint_clips": {"j": [{"variable": "offset_x", "type": "uniform",
      "interpolation": "linear", "samples": [0, 1]}]}, "events": {"1": "closed"}},
    "swing": {"loop": true, "joint_clips": {"j": [{"variable": "offset_x", "type": "uniform",
      "interpolation": "linear", "samples": [0, 1]}]}, "events": {"1": "swung"}}}
})");
    const auto run = run_armlint({"plot", file});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find(R"(<g class="event never" data-event="closed" data-time="1" )"
                           R"(data-fires="never">)"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("closed @ 1 (never fires)"), std::string::npos);
    EXPECT_NE(run.out.find(R"(<g class="event" data-event="swung" data-time="1">)"),
              std::string::npos);
    EXPECT_EQ(run.out.find("swung @ 1 (never fires)"), std::string::npos);
}

// A clip of 200,000 samples draws in under 1 MB (a few points per pixel column), its extremes
// and its events still there.
TEST(PlotCli, ADenseClipDrawsASmallPicture) {
    std::string samples;
    for (int i = 0; i < 200'000; ++i) {
        const int value = i == 123'457 ? 7000 : (i * 7919) % 1000;
        samples += (i == 0 ? "" : ",") + std::to_string(value / 1000.0).substr(0, 5);
    }
    testing::TempDir dir("plot-dense");
    const std::string file =
        dir.write("long.json", R"({"joints": {"arm": {"0": [1]}}, "clips": {"long": {"loop": true,
  "joint_clips": {"arm": [{"variable": "offset_x", "type": "uniform", "interpolation": "linear",
  "samples": [)" + samples + R"(]}]}, "events": {"0.5": "half"}}}})");
    const auto run = run_armlint({"plot", file});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_LT(run.out.size(), 1'000'000u);
    EXPECT_NE(run.out.find(R"(data-sample="123457")"), std::string::npos);
    EXPECT_NE(run.out.find(R"(data-value="7")"), std::string::npos);
    EXPECT_NE(run.out.find(R"(<g class="event" data-event="half" data-time="0.5")"),
              std::string::npos);
    EXPECT_EQ(count_of(run.out, "<path class=\"curve\""), 1u);
}

}  // namespace
}  // namespace armlint
