// The options of `plot` and `preview` read as everywhere else: --clip and --joint take lists
// (comma-separated or repeated), and -o's extension says the format in any case.
#include <gtest/gtest.h>

#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/temp_pack.hpp"

namespace armlint {
namespace {

using testing::count_of;
using testing::run_armlint;

const std::string kPiston = "samples/good/piston.json";
const std::string kPress = "samples/pack/assets/armlint_demo/armatures/block/press.json";

TEST(PictureOptions, PlotClipAndJointTakeCommasAndRepetitionAlike) {
    const auto commas = run_armlint({"plot", kPiston, "--clip", "extend,retract"});
    ASSERT_EQ(commas.exit_code, 0) << commas.err;
    EXPECT_EQ(commas.out,
              run_armlint({"plot", kPiston, "--clip", "extend", "--clip", "retract"}).out);
    EXPECT_EQ(count_of(commas.out, R"(<path class="curve" data-clip="extend")"), 3u);
    EXPECT_NE(count_of(commas.out, R"(<path class="curve" data-clip="retract")"), 0u);
    const auto one = run_armlint({"plot", kPiston, "--clip", "extend"});
    EXPECT_EQ(count_of(one.out, R"(<path class="curve" data-clip="retract")"), 0u);
    const auto joints = run_armlint({"plot", kPiston, "--joint", "head,rod"});
    EXPECT_EQ(joints.exit_code, 0) << joints.err;
    EXPECT_EQ(joints.out, run_armlint({"plot", kPiston, "--joint", "head", "--joint", "rod"}).out);
    // A second word is not a second value: the same hint as for --select.
    const auto spaced = run_armlint({"plot", kPiston, "--clip", "extend", "retract"});
    EXPECT_EQ(spaced.exit_code, 2);
    EXPECT_NE(spaced.err.find("--clip takes one value at a time: write '--clip extend,retract'"),
              std::string::npos)
        << spaced.err;
    const std::string help = run_armlint({"help", "plot"}).out;
    EXPECT_NE(help.find("--clip NAME[,NAME...]"), std::string::npos) << help;
    EXPECT_NE(help.find("--joint NAME[,NAME...]"), std::string::npos) << help;
}

TEST(PictureOptions, PreviewClipTakesAListForThePageAndOneClipForAFrame) {
    testing::TempDir dir("preview-clips");
    const std::string page = (dir.path() / "p.html").string();
    const auto both =
        run_armlint({"preview", kPress, "--frames", "2", "--clip", "open,work", "-o", page});
    ASSERT_EQ(both.exit_code, 0) << both.err;
    const std::string html = testing::read_file(page);
    EXPECT_NE(html.find("data-name=\"open\""), std::string::npos);
    EXPECT_NE(html.find("data-name=\"work\""), std::string::npos);
    ASSERT_EQ(
        run_armlint({"preview", kPress, "--frames", "2", "--clip", "work", "-o", page}).exit_code,
        0);
    const std::string one = testing::read_file(page);
    EXPECT_NE(one.find("data-name=\"work\""), std::string::npos);
    EXPECT_EQ(one.find("data-name=\"open\""), std::string::npos);
    const auto frame = run_armlint({"preview", kPress, "--clip", "open", "--clip", "work"});
    EXPECT_EQ(frame.exit_code, 2);
    EXPECT_NE(frame.err.find("armlint: an SVG frame shows one clip"), std::string::npos)
        << frame.err;
    const auto unknown = run_armlint({"preview", kPress, "--clip", "open,shut"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("no clip `shut`"), std::string::npos) << unknown.err;
}

TEST(PictureOptions, TheOutputExtensionSaysTheFormatInAnyCase) {
    testing::TempDir dir("picture-case");
    for (const char* name : {"a.HTML", "b.Htm", "c.html"}) {
        const std::string path = (dir.path() / name).string();
        const auto plot = run_armlint({"plot", kPiston, "-o", path});
        ASSERT_EQ(plot.exit_code, 0) << plot.err;
        EXPECT_EQ(testing::read_file(path).rfind("<!DOCTYPE html>", 0), 0u) << name;
        const auto preview = run_armlint({"preview", kPress, "--frames", "2", "-o", path});
        ASSERT_EQ(preview.exit_code, 0) << preview.err;
        EXPECT_EQ(testing::read_file(path).rfind("<!DOCTYPE html>", 0), 0u) << name;
    }
    const std::string svg = (dir.path() / "d.SVG").string();
    ASSERT_EQ(run_armlint({"plot", kPiston, "-o", svg}).exit_code, 0);
    EXPECT_EQ(testing::read_file(svg).rfind("<svg", 0), 0u);
}

}  // namespace
}  // namespace armlint
