// SPDX-License-Identifier: MIT
// A persistent pool of worker threads that runs one task per frame on every thread, the caller included.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace lumigraph {

/// Threads persist across frames, so a frame costs one wake-up, not thread creation. The calling (master) thread
/// takes part as worker 0; run() returns when every worker has finished the task.
class WorkerPool {
  public:
    /// `threads` >= 1 workers in all (the caller plus threads - 1 pool threads).
    explicit WorkerPool(int threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int thread_count() const { return int(m_threads.size()) + 1; }
    /// Calls task(worker) once on each worker 0 .. thread_count()-1, concurrently; rethrows the first exception.
    void run(const std::function<void(int worker)>& task);

    /// Most threads a pool may be asked for.
    static constexpr int max_threads = 1024;
    /// Threads to use for `requested` (0 = all hardware threads); throws lumigraph::Error if outside 0..max_threads.
    static int resolve_thread_count(int requested);

  private:
    void worker_main(int worker);

    std::vector<std::thread> m_threads;
    const std::function<void(int)>* m_task = nullptr;
    std::atomic<std::uint64_t> m_generation{0};
    std::atomic<int> m_pending{0};
    std::atomic<bool> m_stop{false};
    std::exception_ptr m_error;
    std::atomic_flag m_error_set = ATOMIC_FLAG_INIT;
};

} // namespace lumigraph
