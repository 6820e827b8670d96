// A file is read once: the bytes it was checked in are the ones its diagnostics are placed in
// (pack/pipeline_file.cpp keeps a small file's bytes from its check to its report).
#include <gtest/gtest.h>

#include <fstream>

#include "pack/pipeline.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

TEST(PipelineBytes, DiagnosticsArePlacedInTheBytesTheFileWasCheckedIn) {
    testing::TempDir dir("pipeline-bytes");
    const std::string path =
        dir.write("assets/m/armatures/block/lid.json",
                  "{\"joints\": {\"lid\": {\"0\": [1.0]}},\n \"clips\": {}, \"bogus\": 1}\n");
    RunOptions options;
    options.paths = {path};
    options.jobs = 1;
    // Rewritten as soon as it has been checked, before its report is made.
    options.progress = [&](std::size_t, std::size_t) {
        std::ofstream(path, std::ios::binary | std::ios::trunc) << "{}\n\n\n";
    };
    const RunResult result = run_check(options);
    ASSERT_EQ(result.reports.size(), 1u);
    const FileReport& report = result.reports[0];
    ASSERT_FALSE(report.diagnostics.empty());
    const std::string lines[] = {"{\"joints\": {\"lid\": {\"0\": [1.0]}},",
                                 " \"clips\": {}, \"bogus\": 1}"};
    bool bogus_placed = false;
    for (const Diagnostic& d : report.diagnostics) {
        ASSERT_TRUE(d.location.start.line == 1 || d.location.start.line == 2) << d.message;
        EXPECT_EQ(d.location.line_text, lines[d.location.start.line - 1]) << d.message;
        bogus_placed |= d.message.find("bogus") != std::string::npos && d.location.start.line == 2;
    }
    EXPECT_TRUE(bogus_placed);
}

}  // namespace
}  // namespace armlint
