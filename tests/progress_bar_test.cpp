// SPDX-License-Identifier: MIT
// Progress bar: drawn only on a terminal, safe to call from several threads, finish() idempotent.
#include "lumigraph/core/progress_bar.h"

#include <gtest/gtest.h>

#include <thread>
#include <unistd.h>
#include <vector>

using namespace lumigraph;

TEST(ProgressBar, EnabledExactlyWhenStderrIsATerminal) {
    ProgressBar bar("test");
    EXPECT_EQ(bar.enabled(), ::isatty(STDERR_FILENO) == 1);
}

TEST(ProgressBar, UpdatesFromSeveralThreadsAndRepeatedFinishAreSafe) {
    ProgressBar bar("test", std::chrono::milliseconds(0));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&bar, t] {
            for (int i = 0; i <= 100; ++i) bar.update((i + t) / 100.0);
        });
    for (std::thread& t : threads) t.join();
    bar.update(-1.0);
    bar.update(2.0);
    bar.finish();
    bar.finish();
    bar.update(0.5);
    SUCCEED();
}
