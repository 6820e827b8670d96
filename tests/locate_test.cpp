// Placing diagnostics (core/locate.cpp): every token's start, line and column, and its source
// line, from about one read of the file however many diagnostics it has.
#include <gtest/gtest.h>

#include <string>

#include "armlint/check.hpp"
#include "armlint/source.hpp"

namespace armlint {
namespace {

// A source in memory that counts how often it is read.
class CountingSource final : public Source {
  public:
    explicit CountingSource(std::string bytes) : Source("test.json"), bytes_(std::move(bytes)) {}
    std::size_t read_at(std::size_t offset, char* buffer, std::size_t size) override {
        ++reads;
        if (offset >= bytes_.size()) return 0;
        const std::size_t n = std::min(size, bytes_.size() - offset);
        bytes_.copy(buffer, n, offset);
        return n;
    }
    std::size_t reads = 0;

  private:
    std::string bytes_;
};

TEST(Locate, AThousandDiagnosticsCostAFewReadsNotOneEach) {
    std::string json = R"({"joints": {"lid": {"0": [1.0]}}, "clips": {"open": {"loop": true, )"
                       R"("joint_clips": {"lid": [{"variable": "offset_x", "type": "uniform", )"
                       R"("interpolation": "linear", "samples": [)";
    for (int i = 0; i < 1000; ++i)
        json += std::string(i == 0 ? "" : ",\n  ") + "\"1\"";  // K108 each, on its own line
    json += R"(]}]}, "events": {}}}})";
    MemorySource checked_source("test.json", json);
    CheckOptions options;
    options.max_diagnostics = 2000;
    FileCheck check = check_source(checked_source, options);
    Tally tally;
    std::vector<Diagnostic> diagnostics = take_in_file_order(check.sink, tally);
    ASSERT_EQ(diagnostics.size(), 1000u);
    CountingSource source(json);
    locate(source, diagnostics);
    EXPECT_LE(source.reads, 4u);  // the 7 KB file is one block, read once (and the end probe)
    EXPECT_EQ(diagnostics[0].location.start.line, 1u);
    EXPECT_EQ(diagnostics[999].location.start.line, 1000u);
    EXPECT_EQ(diagnostics[999].location.start.column, 3u);
    EXPECT_EQ(diagnostics[999].location.line_text, "  \"1\"]}]}, \"events\": {}}}}");
}

}  // namespace
}  // namespace armlint
