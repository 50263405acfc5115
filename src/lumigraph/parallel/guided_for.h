// SPDX-License-Identifier: MIT
// The parallel loop every stage uses: items from a guided queue on every worker of the pool.
#pragma once

#include "lumigraph/parallel/guided_queue.h"
#include "lumigraph/parallel/worker_pool.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <type_traits>
#include <vector>

namespace lumigraph {

struct GuidedForResult {
    std::vector<std::size_t> items_per_worker; ///< items each worker ran
    std::size_t finished = 0;                  ///< items run in all
};

/// Runs body(item, worker) for items 0 .. count-1 on every worker of `pool`, in guided chunks (GuidedQueue). A body
/// that returns bool stops its worker by returning false (an interrupt, a failure): the worker takes no more items.
/// `progress(finished)`, if set, is called on worker 0 after each of its chunks with the items finished so far.
template <class Body>
GuidedForResult guided_for(WorkerPool& pool, std::size_t count, Body&& body,
                           const std::function<void(std::size_t finished)>& progress = {}) {
    GuidedQueue queue(count, pool.thread_count());
    GuidedForResult result;
    result.items_per_worker.assign(std::size_t(pool.thread_count()), 0);
    std::atomic<std::size_t> finished{0};
    pool.run([&](int worker) {
        std::size_t begin, end;
        while (queue.take(begin, end)) {
            std::size_t item = begin;
            bool stop = false;
            for (; item < end; ++item) {
                if constexpr (std::is_same_v<std::invoke_result_t<Body&, std::size_t, int>, bool>) {
                    if (!body(item, worker)) {
                        stop = true;
                        break;
                    }
                } else {
                    body(item, worker);
                }
            }
            result.items_per_worker[std::size_t(worker)] += item - begin;
            const std::size_t so_far = finished.fetch_add(item - begin) + (item - begin);
            if (worker == 0 && progress) progress(so_far);
            if (stop) return;
        }
    });
    result.finished = finished.load();
    return result;
}

} // namespace lumigraph
