// parallel_for (core/parallel.hpp): every index once, and a thread only where it pays.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "core/parallel.hpp"

namespace armlint {
namespace {

TEST(Parallel, AThreadIsStartedOnlyForEachPerThreadItems) {
    EXPECT_EQ(job_count(2, 1), 1u);
    EXPECT_EQ(job_count(2, 2), 2u);
    EXPECT_EQ(job_count(2, 3, 2), 1u);  // a one-file run: the armature and its model
    EXPECT_EQ(job_count(2, 4, 2), 2u);
    EXPECT_EQ(job_count(8, 100, 32), 3u);
    EXPECT_EQ(job_count(2, 0, 32), 1u);
}

TEST(Parallel, EveryIndexRunsOnceOnTheThreadsItMayUse) {
    for (std::size_t per_thread : {1u, 2u, 32u}) {
        std::vector<std::atomic<int>> runs(100);
        std::mutex lock;
        std::set<std::thread::id> threads;
        parallel_for(
            runs.size(), 2,
            [&](std::size_t i) {
                ++runs[i];
                std::lock_guard<std::mutex> hold(lock);
                threads.insert(std::this_thread::get_id());
            },
            per_thread);
        for (const auto& r : runs)
            EXPECT_EQ(r.load(), 1);
        EXPECT_LE(threads.size(), job_count(2, runs.size(), per_thread));
    }
    std::set<std::thread::id> few;
    parallel_for(
        3, 2, [&](std::size_t) { few.insert(std::this_thread::get_id()); }, 2);
    EXPECT_EQ(few, std::set<std::thread::id>{std::this_thread::get_id()});
}

}  // namespace
}  // namespace armlint
