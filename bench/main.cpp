// armlint_bench [--large-mb 100] [--pack-files 2000] [--dir /tmp/armlint-bench] [--runs 3]
//               [--armlint PATH] [--only lsp]
//
// Generates (or reuses) the inputs, then measures in one run and on the same bytes: the bare
// RapidJSON SAX pass, armlint's checker in-process and the whole `armlint check` process, and
// prints throughput, peak RSS and the ratios against the targets. Each time is the best
// (minimum) of --runs repetitions; MB are 10^6 bytes.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "generate.hpp"
#include "lsp_latency.hpp"
#include "measure.hpp"

namespace armlint::bench {
namespace {

struct Settings {
    double large_mb = 100;
    std::size_t pack_files = 2000;
    std::string dir = "/tmp/armlint-bench";
    int runs = 3;
    std::string armlint = ARMLINT_BINARY;
    std::string only;  // "lsp": only the language server's re-check latency
};

[[noreturn]] void usage(const char* message) {
    std::fprintf(stderr,
                 "armlint_bench: %s\nusage: armlint_bench [--large-mb N] [--pack-files N] "
                 "[--dir DIR] [--runs N] [--armlint PATH] [--only lsp]\n",
                 message);
    std::exit(2);
}

Settings parse(int argc, char** argv) {
    Settings s;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "-h" || arg == "--help") usage("help");
        if (i + 1 >= argc) usage("every option takes a value");
        const char* value = argv[++i];
        if (arg == "--large-mb") {
            s.large_mb = std::atof(value);
        } else if (arg == "--pack-files") {
            s.pack_files = static_cast<std::size_t>(std::atol(value));
        } else if (arg == "--dir") {
            s.dir = value;
        } else if (arg == "--runs") {
            s.runs = std::atoi(value);
        } else if (arg == "--armlint") {
            s.armlint = value;
        } else if (arg == "--only" && std::string_view(value) == "lsp") {
            s.only = value;
        } else {
            usage("unknown option");
        }
    }
    if (s.large_mb <= 0 || s.pack_files == 0 || s.runs <= 0) usage("values must be positive");
    return s;
}

std::string first_line_of(const std::string& path, std::string_view prefix) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with(prefix)) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    }
    return "unknown";
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

// ru_maxrss is in KiB; every size the benchmark prints is in MB (10^6 bytes).
double megabytes(long kb) {
    return static_cast<double>(kb) * 1024.0 / 1e6;
}

struct Row {
    std::string name;
    double seconds = 1e300;
    double bytes = 0;
    double files = 0;
    long rss_kb = 0;
    void keep(double s) { seconds = std::min(seconds, s); }
};

void print_row(const Row& r) {
    const std::string mbs = r.bytes > 0 ? fmt::format("{:9.1f}", r.bytes / 1e6 / r.seconds) : "";
    const std::string fps = r.files > 1 ? fmt::format("{:9.0f}", r.files / r.seconds) : "";
    const std::string rss = r.rss_kb > 0 ? fmt::format("{:6.1f} MB", megabytes(r.rss_kb)) : "";
    fmt::print("  {:<42} {:>10.2f} ms {:>9} {:>9} {:>10}\n", r.name, r.seconds * 1e3, mbs, fps,
               rss);
}

// Prints one target line; returns whether it passed.
bool print_target(std::string_view name, const std::string& measured, std::string_view target,
                  bool pass) {
    fmt::print("  {:<44} {:>12} {:>10}   {}\n", name, measured, target, pass ? "PASS" : "FAIL");
    return pass;
}

[[noreturn]] void invalid_inputs(std::string_view what) {
    fmt::print(stderr, "armlint_bench: {}; the benchmark's inputs must be valid\n", what);
    std::exit(1);
}

int run(Settings s) {
    s.dir = std::filesystem::absolute(s.dir).lexically_normal().string();
    if (s.only == "lsp") return measure_lsp_recheck(s.dir, s.armlint, s.runs) ? 0 : 1;
    fmt::print("armlint_bench: {} CPUs ({}), load average {}\n", sysconf(_SC_NPROCESSORS_ONLN),
               first_line_of("/proc/cpuinfo", "model name"), load_average());
    const double gen_start = now_seconds();
    const Inputs in =
        prepare_inputs(s.dir, static_cast<std::uint64_t>(s.large_mb * 1e6), s.pack_files);
    fmt::print(
        "inputs in {} ({} in {:.1f} s): large.json {:.1f} MB; pack/ {} armatures and their "
        "models, {} files, {:.2f} MB ({:.0f} bytes each on average), and pack.jar of them\n",
        s.dir, in.reused ? "reused" : "generated", now_seconds() - gen_start, in.large_bytes / 1e6,
        in.pack_armatures.size(), in.pack_files.size(), in.pack_bytes / 1e6,
        static_cast<double>(in.pack_bytes) / static_cast<double>(in.pack_files.size()));
    const std::vector<std::string> large = {in.large_path};
    const std::string& small = in.pack_armatures.front();
    const std::string bin = s.armlint;
    // Children run in the benchmark's folder, so no armlint configuration file applies.
    auto spawn = [&](const std::vector<std::string>& argv, bool hide_stderr = false) {
        return run_process(argv, s.dir, hide_stderr);
    };
    // A measured run must succeed, or its time means nothing.
    auto timed = [&](const std::vector<std::string>& argv) {
        const ProcessResult p = spawn(argv);
        if (p.exit_code != 0) {
            invalid_inputs(fmt::format("`{}` exited with {}", fmt::join(argv, " "), p.exit_code));
        }
        return p;
    };

    // Does `armlint check` take -j yet? A usage error (exit 2) means it does not.
    const bool has_jobs = spawn({bin, "check", "-q", "-j", "1", small}, true).exit_code != 2;
    auto pack_cmd = [&](const char* jobs, const std::string& target) {
        std::vector<std::string> cmd = {bin, "check", "-q"};
        if (has_jobs) cmd.insert(cmd.end(), {"-j", jobs});
        cmd.push_back(target);
        return cmd;
    };

    // Warm-up (page cache) and validation: every generated file is clean.
    if (const PassResult b = bare_pass(large); b.failures)
        invalid_inputs("the large file is not JSON");
    if (const PassResult c = check_pass(large); c.diagnostics || c.failures) {
        invalid_inputs(fmt::format("the large file has {} diagnostics", c.diagnostics));
    }
    if (const PassResult c = check_pass(in.pack_files); c.diagnostics || c.failures) {
        invalid_inputs(fmt::format("the pack has {} diagnostics", c.diagnostics));
    }
    timed(pack_cmd("2", in.pack_dir));  // also: no cross-file finding in the folder ...
    timed(pack_cmd("2", in.pack_jar));  // ... or in the jar (exit 0)

    const double large_bytes = static_cast<double>(in.large_bytes);
    const double pack_bytes = static_cast<double>(in.pack_bytes);
    const double pack_n = static_cast<double>(in.pack_files.size());
    Row large_bare{"large: bare SAX pass", 1e300, large_bytes};
    Row large_check{"large: check_source in-process", 1e300, large_bytes};
    Row large_proc{"large: armlint check (whole process)", 1e300, large_bytes};
    Row pack_bare{"pack: bare SAX pass, one process", 1e300, pack_bytes, pack_n};
    Row pack_check{"pack: check_source in-process", 1e300, pack_bytes, pack_n};
    Row pack_j1{
        has_jobs ? "pack: armlint check -j 1 (whole process)" : "pack: armlint check (no -j yet)",
        1e300, pack_bytes, pack_n};
    Row pack_j2{
        has_jobs ? "pack: armlint check -j 2 (whole process)" : "pack: armlint check (no -j yet)",
        1e300, pack_bytes, pack_n};
    Row pack_jar{"pack.jar: armlint check -j 2 (whole process)", 1e300, pack_bytes, pack_n};
    Row one{"one small file: armlint check (process)", 1e300, 0, 1};
    Row floor{"reference: /bin/true (process)", 1e300, 0, 1};

    for (int r = 0; r < s.runs; ++r) {
        large_bare.keep(bare_pass(large).seconds);
        large_check.keep(check_pass(large).seconds);
        const ProcessResult lp = timed({bin, "check", "-q", in.large_path});
        large_proc.keep(lp.seconds);
        large_proc.rss_kb = std::max(large_proc.rss_kb, lp.max_rss_kb);
        pack_bare.keep(bare_pass(in.pack_files).seconds);
        pack_check.keep(check_pass(in.pack_files).seconds);
        const ProcessResult p1 = timed(pack_cmd("1", in.pack_dir));
        pack_j1.keep(p1.seconds);
        pack_j1.rss_kb = std::max(pack_j1.rss_kb, p1.max_rss_kb);
        const ProcessResult p2 = timed(pack_cmd("2", in.pack_dir));
        pack_j2.keep(p2.seconds);
        pack_j2.rss_kb = std::max(pack_j2.rss_kb, p2.max_rss_kb);
        const ProcessResult pj = timed(pack_cmd("2", in.pack_jar));
        pack_jar.keep(pj.seconds);
        pack_jar.rss_kb = std::max(pack_jar.rss_kb, pj.max_rss_kb);
    }
    // The checker's own peak: check_source in a forked child. A child that does nothing shows
    // how much of that it inherits from this process at fork.
    const long fork_baseline_kb = run_in_child([] { return 0; }).max_rss_kb;
    large_check.rss_kb =
        run_in_child([&] { return check_pass(large).diagnostics ? 1 : 0; }).max_rss_kb;
    for (int i = 0; i < 20; ++i) {
        const ProcessResult p = timed({bin, "check", "-q", small});
        one.keep(p.seconds);
        one.rss_kb = std::max(one.rss_kb, p.max_rss_kb);
        const ProcessResult t = timed({"/bin/true"});
        floor.keep(t.seconds);
        floor.rss_kb = std::max(floor.rss_kb, t.max_rss_kb);
    }

    fmt::print("\nbest of {} runs (one small file: best of 20){}\n", s.runs,
               has_jobs ? ""
                        : "; NOTE: `armlint check -j` is not there yet (usage error), "
                          "both pack process rows run without -j");
    fmt::print("  {:<42} {:>13} {:>9} {:>9} {:>10}\n", "measurement", "wall", "MB/s", "files/s",
               "peak RSS");
    for (const Row* r : {&large_bare, &large_check, &large_proc, &pack_bare, &pack_check, &pack_j1,
                         &pack_j2, &pack_jar, &one, &floor})
        print_row(*r);
    fmt::print("  (peak RSS of a forked child that does nothing: {:.1f} MB, included above)\n",
               megabytes(fork_baseline_kb));

    fmt::print("\n  {:<44} {:>12} {:>10}   result\n", "target", "measured", "target");
    int failed = 0;
    const double throughput_ratio = large_bare.seconds / large_check.seconds;
    failed +=
        !print_target("large: checker / bare SAX throughput",
                      fmt::format("{:.2f}", throughput_ratio), ">= 0.70", throughput_ratio >= 0.70);
    failed += !print_target("large: checker peak RSS",
                            fmt::format("{:.1f} MB", megabytes(large_check.rss_kb)), "<= 16 MB",
                            megabytes(large_check.rss_kb) <= 16);
    const double pack_ratio = pack_j2.seconds / pack_bare.seconds;
    failed += !print_target(has_jobs ? "pack: -j 2 process time / bare SAX pass"
                                     : "pack: process time (no -j) / bare SAX pass",
                            fmt::format("{:.2f}", pack_ratio), "<= 2.50", pack_ratio <= 2.5);
    const double jar_ratio = pack_jar.seconds / pack_j2.seconds;
    failed += !print_target("pack.jar: process time / the folder's",
                            fmt::format("{:.2f}", jar_ratio), "<= 1.50", jar_ratio <= 1.5);
    const double speedup = pack_j1.seconds / pack_j2.seconds;
    failed += !print_target("pack: -j 2 speedup over -j 1",
                            has_jobs ? fmt::format("{:.2f}", speedup) : "n/a (no -j)", ">= 1.60",
                            has_jobs && speedup >= 1.6);
    failed +=
        !print_target("one small file: whole process", fmt::format("{:.2f} ms", one.seconds * 1e3),
                      "<= 5 ms", one.seconds <= 0.005);
    fmt::print("  also: in-process check / bare pass time: large {:.2f}, pack {:.2f}\n",
               large_check.seconds / large_bare.seconds, pack_check.seconds / pack_bare.seconds);
    failed += !measure_lsp_recheck(s.dir, bin, s.runs);
    fmt::print("{} of 7 targets failed; load average at the end {}\n", failed, load_average());
    return failed == 0 ? 0 : 1;
}

}  // namespace
}  // namespace armlint::bench

int main(int argc, char** argv) {
    return armlint::bench::run(armlint::bench::parse(argc, argv));
}
