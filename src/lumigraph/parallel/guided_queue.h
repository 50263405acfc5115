// SPDX-License-Identifier: MIT
// Guided self-scheduling: workers take chunks of a frame's work items in monotonically decreasing amounts.
#pragma once

#include <atomic>
#include <cstddef>

namespace lumigraph {

/// Items 0 .. count-1 (film-plane blocks, ST partitions). Each take() hands out ceil(remaining / (2 * workers))
/// items, at least `min_chunk`, so early chunks are large (little contention) and late ones small (balance).
class GuidedQueue {
  public:
    GuidedQueue(std::size_t count, int workers, std::size_t min_chunk = 1)
        : m_count(count), m_divisor(std::size_t(2 * (workers > 0 ? workers : 1))),
          m_min_chunk(min_chunk ? min_chunk : 1) {}

    /// Claims the next chunk [begin, end); false when the queue is empty. Safe to call from any thread.
    bool take(std::size_t& begin, std::size_t& end) {
        std::size_t next = m_next.load(std::memory_order_relaxed);
        for (;;) {
            if (next >= m_count) return false;
            const std::size_t remaining = m_count - next;
            std::size_t chunk = (remaining + m_divisor - 1) / m_divisor;
            if (chunk < m_min_chunk) chunk = m_min_chunk;
            if (chunk > remaining) chunk = remaining;
            if (m_next.compare_exchange_weak(next, next + chunk, std::memory_order_relaxed)) {
                begin = next;
                end = next + chunk;
                return true;
            }
        }
    }

    std::size_t count() const { return m_count; }

  private:
    std::size_t m_count;
    std::size_t m_divisor;
    std::size_t m_min_chunk;
    std::atomic<std::size_t> m_next{0};
};

} // namespace lumigraph
