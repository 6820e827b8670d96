// Runs work(i) for every i below `count` on `jobs` threads (0: one per core), the calling
// thread being one of them. Each index is taken once; results go wherever work(i) puts them,
// so the outcome does not depend on the threads' timing.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace armlint {

inline unsigned job_count(unsigned jobs, std::size_t count) {
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    return static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(count, 1)));
}

template <typename Work>
void parallel_for(std::size_t count, unsigned jobs, Work&& work) {
    jobs = job_count(jobs, count);
    std::atomic<std::size_t> next{0};
    auto run = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < count;)
            work(i);
    };
    std::vector<std::thread> threads;
    for (unsigned t = 1; t < jobs; ++t)
        threads.emplace_back(run);
    run();
    for (std::thread& t : threads)
        t.join();
}

}  // namespace armlint
