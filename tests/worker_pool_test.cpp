// SPDX-License-Identifier: MIT
// Worker pool, guided queue and guided_for: every item taken exactly once, chunks never grow, many frames in a row,
// early stops, progress, errors.
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/parallel/guided_queue.h"
#include "lumigraph/parallel/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <cstdio>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace lumigraph;

TEST(GuidedQueue, SerialTakesCoverEveryItemOnceInDecreasingChunks) {
    GuidedQueue q(1000, 4);
    std::size_t b, e, expected = 0, last = ~std::size_t(0);
    while (q.take(b, e)) {
        EXPECT_EQ(b, expected);
        EXPECT_GT(e, b);
        EXPECT_LE(e - b, last);
        last = e - b;
        expected = e;
    }
    EXPECT_EQ(expected, 1000u);
    EXPECT_EQ(last, 1u);
}

TEST(WorkerPool, ParallelFramesTakeEveryItemExactlyOnce) {
    for (int threads : {1, 2, 3, 8}) {
        WorkerPool pool(threads);
        for (int frame = 0; frame < 200; ++frame) {
            const std::size_t n = 37 + frame;
            std::vector<std::atomic<int>> hits(n);
            GuidedQueue q(n, pool.thread_count());
            std::atomic<int> workers_seen{0};
            pool.run([&](int worker) {
                EXPECT_GE(worker, 0);
                EXPECT_LT(worker, threads);
                workers_seen.fetch_add(1);
                std::size_t b, e;
                while (q.take(b, e))
                    for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1);
            });
            EXPECT_EQ(workers_seen.load(), threads);
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "item " << i << " frame " << frame;
        }
    }
}

TEST(WorkerPool, ExceptionInAWorkerReachesTheCallerAndThePoolStaysUsable) {
    WorkerPool pool(3);
    EXPECT_THROW(pool.run([](int worker) {
        if (worker == 2) throw std::runtime_error("boom");
    }),
                 std::runtime_error);
    std::atomic<int> n{0};
    pool.run([&](int) { n.fetch_add(1); });
    EXPECT_EQ(n.load(), 3);
}

TEST(GuidedFor, RunsEveryItemOnceAndCountsThemPerWorker) {
    for (int threads : {1, 2, 5}) {
        WorkerPool pool(threads);
        const std::size_t n = 1003;
        std::vector<std::atomic<int>> hits(n);
        std::vector<std::size_t> progress;
        const GuidedForResult r = guided_for(
            pool, n,
            [&](std::size_t i, int worker) {
                EXPECT_LT(worker, threads);
                hits[i].fetch_add(1);
            },
            [&](std::size_t finished) { progress.push_back(finished); }); // worker 0 only: no lock needed
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
        EXPECT_EQ(r.finished, n);
        std::size_t sum = 0;
        for (const std::size_t c : r.items_per_worker) sum += c;
        EXPECT_EQ(sum, n);
        // Progress comes from worker 0's chunks only (the others may take every chunk when worker 0 starts late):
        // increasing, at most n, and with one worker it reaches n.
        for (std::size_t k = 1; k < progress.size(); ++k) EXPECT_GT(progress[k], progress[k - 1]);
        if (!progress.empty()) EXPECT_LE(progress.back(), n);
        if (threads == 1) {
            ASSERT_FALSE(progress.empty());
            EXPECT_EQ(progress.back(), n);
        }
    }
}

TEST(GuidedFor, ABodyReturningFalseStopsItsWorker) {
    WorkerPool pool(3);
    std::atomic<int> runs{0};
    // Every worker stops at its first item: at most one item per worker runs, and the count says so.
    const GuidedForResult r = guided_for(pool, 500, [&](std::size_t, int) {
        runs.fetch_add(1);
        return false;
    });
    EXPECT_LE(runs.load(), 3);
    EXPECT_EQ(r.finished, 0u); // a stopped item is not finished
}

// `--threads 200` under `ulimit -v`: the pool runs on the threads it could create instead of aborting.
TEST(WorkerPool, ThreadsTheSystemCannotCreateLeaveFewerWorkers) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    GTEST_SKIP() << "sanitizers reserve terabytes of address space: RLIMIT_AS cannot be lowered under them";
#else
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        long pages = 0;
        if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
            std::fclose(f);
        }
        if (pages <= 0) ::_exit(4);
        // Room for about 16 more thread stacks of 8 MiB: 200 threads cannot all exist.
        const rlim_t limit = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGE_SIZE)) + (rlim_t(128) << 20);
        const rlimit rl{limit, limit};
        if (::setrlimit(RLIMIT_AS, &rl) != 0) ::_exit(5);
        int code = 0;
        try {
            WorkerPool pool(200);
            std::atomic<int> ran{0};
            pool.run([&](int) { ran.fetch_add(1); });
            if (pool.thread_count() >= 200) code = 2; // the limit did not bite: the test holds nothing
            if (ran.load() != pool.thread_count()) code = 3;
        } catch (...) {
            code = 6;
        }
        ::_exit(code);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "child died by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0);
#endif
}
