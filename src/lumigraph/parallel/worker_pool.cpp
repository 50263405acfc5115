// SPDX-License-Identifier: MIT
// Persistent worker pool: wake-ups through C++20 atomic wait/notify (futexes), a short spin first.
#include "lumigraph/parallel/worker_pool.h"

#include "lumigraph/core/error.h"

#include <system_error>

namespace lumigraph {
namespace {

/// Spin this many polls before sleeping: frames at hundreds per second arrive sooner than a futex round trip.
constexpr int spin_polls = 20000;

template <typename T, typename Pred> void spin_then_wait(const std::atomic<T>& a, T old, Pred done) {
    for (int i = 0; i < spin_polls; ++i) {
        if (done()) return;
#if defined(__x86_64__)
        __builtin_ia32_pause();
#endif
    }
    while (!done()) a.wait(old, std::memory_order_acquire);
}

} // namespace

int WorkerPool::resolve_thread_count(int requested) {
    const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
    if (requested < 0 || requested > max_threads)
        fail("thread count {} is outside 0..{} (0 = all {} hardware threads)", requested, max_threads, hardware);
    return requested == 0 ? hardware : requested;
}

WorkerPool::WorkerPool(int threads) {
    LUMIGRAPH_CHECK(threads >= 1);
    // A thread the system cannot create (address-space, pids or memory limits) leaves fewer workers, not an
    // abort: every task runs on thread_count() workers, whatever that turns out to be.
    for (int w = 1; w < threads; ++w) {
        try {
            m_threads.emplace_back([this, w] { worker_main(w); });
        } catch (const std::system_error&) {
            break;
        }
    }
}

WorkerPool::~WorkerPool() {
    m_stop.store(true, std::memory_order_release);
    m_generation.fetch_add(1, std::memory_order_acq_rel);
    m_generation.notify_all();
    for (std::thread& t : m_threads) t.join();
}

void WorkerPool::worker_main(int worker) {
    std::uint64_t seen = 0;
    for (;;) {
        spin_then_wait(m_generation, seen, [&] { return m_generation.load(std::memory_order_acquire) != seen; });
        seen = m_generation.load(std::memory_order_acquire);
        if (m_stop.load(std::memory_order_acquire)) return;
        try {
            (*m_task)(worker);
        } catch (...) {
            if (!m_error_set.test_and_set()) m_error = std::current_exception();
        }
        if (m_pending.fetch_sub(1, std::memory_order_acq_rel) == 1) m_pending.notify_one();
    }
}

void WorkerPool::run(const std::function<void(int)>& task) {
    m_task = &task;
    m_error = nullptr;
    m_error_set.clear();
    m_pending.store(int(m_threads.size()), std::memory_order_release);
    m_generation.fetch_add(1, std::memory_order_acq_rel);
    m_generation.notify_all();
    try {
        task(0);
    } catch (...) {
        if (!m_error_set.test_and_set()) m_error = std::current_exception();
    }
    for (int left = m_pending.load(std::memory_order_acquire); left != 0;
         left = m_pending.load(std::memory_order_acquire))
        spin_then_wait(m_pending, left, [&] { return m_pending.load(std::memory_order_acquire) != left; });
    m_task = nullptr;
    if (m_error) std::rethrow_exception(m_error);
}

} // namespace lumigraph
