// SPDX-License-Identifier: MIT
// `rt`: image-order reconstruction (paper 4.1): film plane in cache-sized blocks, guided work queue, SIMD scanlines.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer.h"

namespace lumigraph {

class RtRenderer final : public Renderer {
  public:
    /// Film-plane block size in pixels (the unit of the work queue).
    static constexpr int block_width = 64, block_height = 16;

    /// `light_field` and `pool` must outlive the renderer.
    RtRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool);

    const char* method() const override { return "rt"; }
    FrameStats render(const Camera& camera, Image& out) override;

  private:
    const LightField& m_light_field;
    RenderOptions m_options;
    WorkerPool& m_pool;
};

} // namespace lumigraph
