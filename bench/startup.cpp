#include "startup.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <vector>

#include "measure.hpp"

namespace armlint::bench {

namespace {

bool keep(const std::vector<std::string>& argv, const std::string& dir, double& seconds,
          long& rss_kb) {
    const ProcessResult p = run_process(argv, dir);
    if (p.exit_code != 0) {
        fmt::print(stderr, "armlint_bench: `{}` exited with {}\n", fmt::join(argv, " "),
                   p.exit_code);
        return false;
    }
    seconds = std::min(seconds, p.seconds);
    rss_kb = std::max(rss_kb, p.max_rss_kb);
    return true;
}

}  // namespace

bool measure_startup(const std::string& armlint, const std::string& hello,
                     const std::string& small_file, const std::string& dir, int runs,
                     StartupTimes& t) {
    for (int i = 0; i < runs; ++i) {
        if (!keep({armlint, "check", "-q", small_file}, dir, t.one_file, t.one_file_rss_kb) ||
            !keep({armlint, "--version"}, dir, t.version, t.version_rss_kb) ||
            !keep({hello}, dir, t.hello, t.hello_rss_kb) ||
            !keep({"/bin/true"}, dir, t.true_, t.true_rss_kb)) {
            return false;
        }
    }
    return true;
}

}  // namespace armlint::bench
