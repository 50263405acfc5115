// SPDX-License-Identifier: MIT
// `rt`: image-order reconstruction (paper 4.1): film plane in cache-sized blocks, guided work queue, SIMD scanlines.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/method_spec.h"
#include "lumigraph/render/renderer.h"

#include <chrono>

namespace lumigraph {

/// rt's description, options ("windows") and factory.
MethodSpec rt_method();

/// Counters: "blocks" (film blocks rendered), "simd_vectors" (full vectors computed), "windowed_vectors" (those
/// that fetched by windows).
class RtRenderer final : public Renderer {
  public:
    /// Film-plane block size in pixels (the unit of the work queue).
    static constexpr int block_width = 64, block_height = 16;

    /// `light_field` and `pool` must outlive the renderer. Throws lumigraph::Error on a bad option in options.method
    /// or a slab too large for 32-bit gather indices.
    RtRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool);

    const char* method() const override { return "rt"; }
    FrameStats render(const Camera& camera, Image& out) override;
    std::vector<SumImage> render_sums(const Camera& camera, FrameStats& stats) override;

  private:
    /// --depth stored: reconstruct_block_with_depth per film block, blocks from the same guided queue.
    FrameStats render_with_depth(const Camera& camera, Image& out, std::chrono::steady_clock::time_point start);

    const LightField& m_light_field;
    RenderOptions m_options;
    bool m_texel_windows = true;
    WorkerPool& m_pool;
};

} // namespace lumigraph
