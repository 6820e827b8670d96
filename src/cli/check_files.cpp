#include "cli/check_files.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <memory>
#include <thread>

#include "armlint/check.hpp"

namespace armlint::cli {

FileReport check_input(const Input& input, FileRules rules) {
    FileReport report;
    report.path = input.display;
    std::unique_ptr<Source> source;
    if (input.is_stdin) {
        source = read_stream(stdin, input.display);
    } else {
        std::string error;
        source = FileSource::open(input.path, error);
        if (!source) {
            report.unreadable = true;
            report.read_error = error;
            return report;
        }
    }
    CheckOptions options;
    options.rules = std::move(rules);
    CheckResult result = check_source(*source, options);
    if (auto* file = dynamic_cast<FileSource*>(source.get()); file && file->failed()) {
        report.unreadable = true;
        report.read_error = file->error();
        return report;
    }
    if (!result.diagnostics.empty()) locate(*source, result.diagnostics);
    report.diagnostics = std::move(result.diagnostics);
    report.tally = std::move(result.tally);
    return report;
}

std::vector<FileReport> check_in_parallel(const std::vector<Input>& inputs, unsigned jobs,
                                          const RulesFor& rules_for) {
    std::vector<FileReport> reports(inputs.size());
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, inputs.size()));
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < inputs.size();) {
            reports[i] = check_input(inputs[i], rules_for(inputs[i]));
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 1; t < jobs; ++t)
        threads.emplace_back(work);
    work();
    for (std::thread& t : threads)
        t.join();
    return reports;
}

}  // namespace armlint::cli
