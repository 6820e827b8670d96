// armlint_bench [--large-mb 100] [--pack-files 2000] [--dir /tmp/armlint-bench] [--runs 3]
//               [--armlint PATH] [--hello PATH] [--rows all|startup|sample|lsp]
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
#include "startup.hpp"
#include "stream.hpp"

namespace armlint::bench {
namespace {

struct Settings {
    double large_mb = 100;
    std::size_t pack_files = 2000;
    std::string dir = "/tmp/armlint-bench";
    int runs = 3;
    std::string armlint = ARMLINT_BINARY;
    std::string hello = ARMLINT_HELLO;  // the hello-world reference (hello.cpp)
    bool startup_only = false;          // --rows startup: the start-up rows alone
    bool sample_only = false;           // --rows sample: the sample and plot rows (stream.hpp)
    bool lsp_only = false;  // --rows lsp: the language server's re-check latency (lsp_latency.hpp)
};

[[noreturn]] void usage(const char* message) {
    std::fprintf(
        stderr,
        "armlint_bench: %s\nusage: armlint_bench [--large-mb N] [--pack-files N] "
        "[--dir DIR] [--runs N] [--armlint PATH] [--hello PATH] [--rows all|startup|sample|lsp]\n",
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
        } else if (arg == "--hello") {
            s.hello = value;
        } else if (arg == "--rows") {
            const std::string_view rows = value;
            if (rows != "all" && rows != "startup" && rows != "sample" && rows != "lsp") {
                usage("--rows is all, startup, sample or lsp");
            }
            s.lsp_only = rows == "lsp";
            s.startup_only = rows == "startup";
            s.sample_only = rows == "sample";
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

// The large-file and pack rows: throughput, parallelism, archives.
struct ThroughputRows {
    bool has_jobs = false;
    Row large_bare, large_check, large_proc, pack_bare, pack_check, pack_j1, pack_j2, pack_jar;
    Row noisy_bare, noisy_j2;  // the armatures alone, with their diagnostics printed
    long fork_baseline_kb = 0;
};

ThroughputRows measure_throughput(const Settings& s, const Inputs& in) {
    const std::vector<std::string> large = {in.large_path};
    const std::string& small = in.pack_armatures.front();
    const std::string& bin = s.armlint;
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
    ThroughputRows t;
    // Does `armlint check` take -j yet? A usage error (exit 2) means it does not.
    t.has_jobs = spawn({bin, "check", "-q", "-j", "1", small}, true).exit_code != 2;
    auto pack_cmd = [&](const char* jobs, const std::string& target) {
        std::vector<std::string> cmd = {bin, "check", "-q"};
        if (t.has_jobs) cmd.insert(cmd.end(), {"-j", jobs});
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
    const char* no_jobs = "pack: armlint check (no -j yet)";
    t.large_bare = {"large: bare SAX pass", 1e300, large_bytes};
    t.large_check = {"large: check_source in-process", 1e300, large_bytes};
    t.large_proc = {"large: armlint check (whole process)", 1e300, large_bytes};
    t.pack_bare = {"pack: bare SAX pass, one process", 1e300, pack_bytes, pack_n};
    t.pack_check = {"pack: check_source in-process", 1e300, pack_bytes, pack_n};
    t.pack_j1 = {t.has_jobs ? "pack: armlint check -j 1 (whole process)" : no_jobs, 1e300,
                 pack_bytes, pack_n};
    t.pack_j2 = {t.has_jobs ? "pack: armlint check -j 2 (whole process)" : no_jobs, 1e300,
                 pack_bytes, pack_n};
    t.pack_jar = {"pack.jar: armlint check -j 2 (whole process)", 1e300, pack_bytes, pack_n};
    const double noisy_bytes = static_cast<double>(in.noisy_bytes);
    const double noisy_n = static_cast<double>(in.noisy_files.size());
    t.noisy_bare = {"noisy: bare SAX pass, one process", 1e300, noisy_bytes, noisy_n};
    t.noisy_j2 = {"noisy: armlint check -j 2, printing", 1e300, noisy_bytes, noisy_n};
    auto process_row = [&](Row& row, const std::vector<std::string>& argv) {
        const ProcessResult p = timed(argv);
        row.keep(p.seconds);
        row.rss_kb = std::max(row.rss_kb, p.max_rss_kb);
    };
    for (int r = 0; r < s.runs; ++r) {
        t.large_bare.keep(bare_pass(large).seconds);
        t.large_check.keep(check_pass(large).seconds);
        process_row(t.large_proc, {bin, "check", "-q", in.large_path});
        t.pack_bare.keep(bare_pass(in.pack_files).seconds);
        t.pack_check.keep(check_pass(in.pack_files).seconds);
        process_row(t.pack_j1, pack_cmd("1", in.pack_dir));
        process_row(t.pack_j2, pack_cmd("2", in.pack_dir));
        process_row(t.pack_jar, pack_cmd("2", in.pack_jar));
        t.noisy_bare.keep(bare_pass(in.noisy_files).seconds);
        // Warnings only (K108, M601): exit 0, every diagnostic printed with its source line.
        process_row(t.noisy_j2, {bin, "check", "-j", "2", in.noisy_dir});
    }
    // The checker's own peak: check_source in a forked child. A child that does nothing shows
    // how much of that it inherits from this process at fork.
    t.fork_baseline_kb = run_in_child([] { return 0; }).max_rss_kb;
    t.large_check.rss_kb =
        run_in_child([&] { return check_pass(large).diagnostics ? 1 : 0; }).max_rss_kb;
    return t;
}

// Prints the throughput targets; returns how many failed.
int throughput_targets(const ThroughputRows& t) {
    int failed = 0;
    const double throughput_ratio = t.large_bare.seconds / t.large_check.seconds;
    failed +=
        !print_target("large: checker / bare SAX throughput",
                      fmt::format("{:.2f}", throughput_ratio), ">= 0.85", throughput_ratio >= 0.85);
    failed += !print_target("large: checker peak RSS",
                            fmt::format("{:.1f} MB", megabytes(t.large_check.rss_kb)), "<= 16 MB",
                            megabytes(t.large_check.rss_kb) <= 16);
    const double pack_ratio = t.pack_j2.seconds / t.pack_bare.seconds;
    failed += !print_target(t.has_jobs ? "pack: -j 2 process time / bare SAX pass"
                                       : "pack: process time (no -j) / bare SAX pass",
                            fmt::format("{:.2f}", pack_ratio), "<= 1.60", pack_ratio <= 1.6);
    const double noisy_ratio = t.noisy_j2.seconds / t.noisy_bare.seconds;
    failed += !print_target("noisy: -j 2 printing / bare SAX pass",
                            fmt::format("{:.2f}", noisy_ratio), "<= 2.00", noisy_ratio <= 2.0);
    const double jar_ratio = t.pack_jar.seconds / t.pack_j2.seconds;
    failed += !print_target("pack.jar: process time / the folder's",
                            fmt::format("{:.2f}", jar_ratio), "<= 1.20", jar_ratio <= 1.2);
    const double speedup = t.pack_j1.seconds / t.pack_j2.seconds;
    failed += !print_target("pack: -j 2 speedup over -j 1",
                            t.has_jobs ? fmt::format("{:.2f}", speedup) : "n/a (no -j)", ">= 1.70",
                            t.has_jobs && speedup >= 1.7);
    return failed;
}

// Prints the start-up targets; returns how many failed.
int startup_targets(const StartupTimes& t) {
    int failed = 0;
    failed +=
        !print_target("one small file: whole process", fmt::format("{:.2f} ms", t.one_file * 1e3),
                      "<= 5 ms", t.one_file <= 0.005);
    const double file_ratio = t.one_file / t.hello;
    failed += !print_target("one small file over hello-world", fmt::format("{:.2f}x", file_ratio),
                            "<= 1.50x", file_ratio <= 1.5);
    const double version_ratio = t.version / t.hello;
    failed +=
        !print_target("armlint --version over hello-world", fmt::format("{:.2f}x", version_ratio),
                      "<= 1.50x", version_ratio <= 1.5);
    return failed;
}

int run(Settings s) {
    s.dir = std::filesystem::absolute(s.dir).lexically_normal().string();
    fmt::print("armlint_bench: {} CPUs ({}), load average {}\n", sysconf(_SC_NPROCESSORS_ONLN),
               first_line_of("/proc/cpuinfo", "model name"), load_average());
    if (s.lsp_only) return measure_lsp_recheck(s.dir, s.armlint, s.runs) ? 0 : 1;
    if (s.sample_only) {
        const int failed = run_stream_rows(s.armlint, s.dir + "/stream", s.runs);
        fmt::print("{} of {} targets failed; load average at the end {}\n", failed, kStreamTargets,
                   load_average());
        return failed == 0 ? 0 : 1;
    }
    const double gen_start = now_seconds();
    const Inputs in =
        prepare_inputs(s.dir, static_cast<std::uint64_t>(s.large_mb * 1e6), s.pack_files);
    fmt::print(
        "inputs in {} ({} in {:.1f} s): large.json {:.1f} MB; pack/ {} armatures and their "
        "models, {} files, {:.2f} MB ({:.0f} bytes each on average), and pack.jar of them\n",
        s.dir, in.reused ? "reused" : "generated", now_seconds() - gen_start, in.large_bytes / 1e6,
        in.pack_armatures.size(), in.pack_files.size(), in.pack_bytes / 1e6,
        static_cast<double>(in.pack_bytes) / static_cast<double>(in.pack_files.size()));
    ThroughputRows t;
    if (!s.startup_only) t = measure_throughput(s, in);
    constexpr int kStartupRuns = 20;
    StartupTimes up;
    if (!measure_startup(s.armlint, s.hello, in.pack_armatures.front(), s.dir, kStartupRuns, up)) {
        invalid_inputs("a start-up run failed");
    }
    const Row one{"one small file: armlint check (process)", up.one_file, 0, 1, up.one_file_rss_kb};
    const Row version{"armlint --version (process)", up.version, 0, 1, up.version_rss_kb};
    const Row hello{"reference: hello-world (same build)", up.hello, 0, 1, up.hello_rss_kb};
    const Row floor{"reference: /bin/true (process)", up.true_, 0, 1, up.true_rss_kb};

    fmt::print(
        "\nbest of {} runs (start-up rows: best of {}, side by side){}\n", s.runs, kStartupRuns,
        s.startup_only || t.has_jobs ? ""
                                     : "; NOTE: `armlint check -j` is not there yet (usage error), "
                                       "both pack process rows run without -j");
    fmt::print("  {:<42} {:>13} {:>9} {:>9} {:>10}\n", "measurement", "wall", "MB/s", "files/s",
               "peak RSS");
    if (!s.startup_only) {
        for (const Row* r :
             {&t.large_bare, &t.large_check, &t.large_proc, &t.pack_bare, &t.pack_check, &t.pack_j1,
              &t.pack_j2, &t.pack_jar, &t.noisy_bare, &t.noisy_j2})
            print_row(*r);
    }
    for (const Row* r : {&one, &version, &hello, &floor})
        print_row(*r);
    if (!s.startup_only) {
        fmt::print("  (peak RSS of a forked child that does nothing: {:.1f} MB, included above)\n",
                   megabytes(t.fork_baseline_kb));
    }

    fmt::print("\n  {:<44} {:>12} {:>10}   result\n", "target", "measured", "target");
    int failed = (s.startup_only ? 0 : throughput_targets(t)) + startup_targets(up);
    int targets = s.startup_only ? 3 : 9;
    if (!s.startup_only) {
        fmt::print("  also: in-process check / bare pass time: large {:.2f}, pack {:.2f}\n",
                   t.large_check.seconds / t.large_bare.seconds,
                   t.pack_check.seconds / t.pack_bare.seconds);
        // The streaming and editor rows too, so that one run shows every target.
        failed += run_stream_rows(s.armlint, s.dir + "/stream", s.runs);
        failed += !measure_lsp_recheck(s.dir, s.armlint, s.runs);
        targets += kStreamTargets + 1;
    }
    fmt::print("{} of {} targets failed; load average at the end {}\n", failed, targets,
               load_average());
    return failed == 0 ? 0 : 1;
}

}  // namespace
}  // namespace armlint::bench

int main(int argc, char** argv) {
    return armlint::bench::run(armlint::bench::parse(argc, argv));
}
