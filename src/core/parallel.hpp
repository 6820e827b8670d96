// Runs work(i) for every i below `count` on `jobs` threads (0: one per core), the calling
// thread being one of them. Each index is taken once; results go wherever work(i) puts them,
// so the outcome does not depend on the threads' timing.
//
// A thread is started only for each `per_thread` items: starting and joining one costs about
// 75 us on the bench machine, more than checking a small file or sniffing a few, so the model
// beside a one-file run's armature is checked on the calling thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace armlint {

inline unsigned job_count(unsigned jobs, std::size_t count, std::size_t per_thread = 1) {
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t useful =
        std::max<std::size_t>(count / std::max<std::size_t>(per_thread, 1), 1);
    return static_cast<unsigned>(std::min<std::size_t>(jobs, useful));
}

template <typename Work>
void parallel_for(std::size_t count, unsigned jobs, Work&& work, std::size_t per_thread = 1) {
    jobs = job_count(jobs, count, per_thread);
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
