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

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lumigraph {

/// One distributed frame's cost on this rank (rank 0: the frame's; counters "render_ms", "render_cpu_ms" (the
/// process's CPU time during the render: immune to ranks waiting for a core), "composite_ms", "gather_ms",
/// "finish_ms" and the maxima over ranks "render_ms_max", "render_cpu_ms_max", "composite_ms_max").
struct DistributedFrame {
    FrameStats stats;
    CompositeTimes composite;
    double render_ms = 0, finish_ms = 0;
};

class DistributedRenderer {
  public:
    /// Collective: every rank reads its share of `path` (read_light_field_share, refusing a share above a non-zero
    /// `memory_limit` in bytes), then makes `method`'s renderer over it. A failure on any rank throws AgreedError on
    /// every rank. `pool` must outlive the renderer.
    DistributedRenderer(const MpiWorld& world, const std::string& path, const std::string& method,
                        const RenderOptions& options, WorkerPool& pool, std::uint64_t memory_limit = 0);

    /// Collective: renders `camera`; on rank 0 `out` receives the frame, bit-identical to the single-process render.
    /// A failure on any rank before compositing throws AgreedError on every rank.
    DistributedFrame render(const Camera& camera, Image& out);

    /// Frame `index` of a sequence, on rank 0 (elsewhere the image is empty). stats.milliseconds is the time since the
    /// previous frame was delivered (the first: since its render began), so the frames' times add up to the wall time.
    using FrameSink = std::function<void(std::size_t index, const Image& frame, const DistributedFrame& f)>;
    /// Collective: renders `cameras` in order with one frame of latency: frame n is composited on a compositing
    /// thread (its own communicator) while frame n + 1 renders, as gl's pipes overlap frames; where MPI gives no
    /// MPI_THREAD_MULTIPLE, frame by frame. Frames are bit-identical to render()'s. Failures as in render().
    void render_sequence(const std::vector<Camera>& cameras, const FrameSink& sink);

    /// Rank 0's method renderer (for layers such as sw's "intermediate" after a frame).
    const Renderer& renderer() const { return *m_renderer; }
    /// Samples this rank holds, and the whole light field's.
    std::size_t share_samples() const { return m_share_samples; }
    std::size_t total_samples() const { return m_total_samples; }

  private:
    /// One frame's sums composited: the resolved images (rank 0: whole; elsewhere empty) and what it cost.
    struct Composited {
        std::vector<Image> resolved;
        std::int64_t covered = 0;
        CompositeTimes times;
    };
    std::vector<SumImage> render_partial(const Camera& camera, FrameStats& method_stats);
    Composited composite(std::vector<SumImage>& sums); ///< sums in place (SumCompositor::composite)
    /// Rank 0 finishes the frame into `out`; every rank sends its render and compositing times to rank 0.
    DistributedFrame finish(const Camera& camera, Composited& c, double render_ms, const FrameStats& method_stats,
                            Image& out);

    const MpiWorld& m_world;
    std::shared_ptr<NodeShare> m_share;
    LightField m_light_field;
    std::unique_ptr<Renderer> m_renderer;
    std::size_t m_share_samples = 0, m_total_samples = 0;
    SumCompositor m_compositor; ///< one frame's compositing at a time, on the compositing thread or this one
};

} // namespace lumigraph
