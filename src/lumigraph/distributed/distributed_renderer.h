// SPDX-License-Identifier: MIT
// A renderer spread over the ranks of an MPI job: each rank holds and renders a Hilbert-interleaved, sample-balanced
// share of every slab's ST nodes as fixed-point sums; the sums are composited (sum_compositor.h) to rank 0, which
// finishes the frame exactly as a single process does.
#pragma once

#include "lumigraph/distributed/mpi_world.h"
#include "lumigraph/distributed/sum_compositor.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer.h"

#include <memory>
#include <string>
#include <vector>

namespace lumigraph {

/// One distributed frame's cost on this rank (rank 0: the frame's; counters "render_ms", "composite_ms",
/// "gather_ms", "finish_ms" and the maxima over ranks "render_ms_max", "composite_ms_max").
struct DistributedFrame {
    FrameStats stats;
    CompositeTimes composite;
    double render_ms = 0, finish_ms = 0;
};

class DistributedRenderer {
  public:
    /// Collective: every rank reads its share of `path` (read_light_field_share), then makes `method`'s renderer over
    /// it. A failure on any rank throws AgreedError on every rank. `pool` must outlive the renderer.
    DistributedRenderer(const MpiWorld& world, const std::string& path, const std::string& method,
                        const RenderOptions& options, WorkerPool& pool);

    /// Collective: renders `camera`; on rank 0 `out` receives the frame, bit-identical to the single-process render.
    /// A failure on any rank before compositing throws AgreedError on every rank.
    DistributedFrame render(const Camera& camera, Image& out);

    /// Rank 0's method renderer (for layers such as sw's "intermediate" after a frame).
    const Renderer& renderer() const { return *m_renderer; }
    /// Samples this rank holds, and the whole light field's.
    std::size_t share_samples() const { return m_share_samples; }
    std::size_t total_samples() const { return m_total_samples; }

  private:
    const MpiWorld& m_world;
    std::shared_ptr<NodeShare> m_share;
    LightField m_light_field;
    std::unique_ptr<Renderer> m_renderer;
    std::size_t m_share_samples = 0, m_total_samples = 0;
};

} // namespace lumigraph
