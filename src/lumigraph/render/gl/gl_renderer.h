// SPDX-License-Identifier: MIT
// `gl`: object-order reconstruction on the graphics pipeline (paper 4.2): pipes, tiled UV textures, compositing.
#pragma once

#include "lumigraph/analysis/tile_set.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer.h"

#include <functional>
#include <memory>
#include <vector>

namespace lumigraph {

/// options.gl.pipes GL contexts, one thread each, each drawing the ST nodes dealt to it along a Hilbert curve through
/// its own texture cache; the pool's threads composite the partial images in strips. Any number of pipes and tiles
/// gives the same image bit for bit (docs/gl.md). Throws lumigraph::Error if no headless GL context can be made.
class GlRenderer final : public Renderer {
  public:
    /// `light_field` and `pool` must outlive the renderer.
    GlRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool);
    ~GlRenderer() override;

    const char* method() const override { return "gl"; }
    FrameStats render(const Camera& camera, Image& out) override;

    /// Renders a camera sequence with compositing of frame n overlapped with the pipes rendering frame n+1 (one frame
    /// of latency); `sink(n, image, stats)` receives the frames in order. stats.milliseconds is the time from the
    /// frame's start to its image.
    void render_sequence(const std::vector<Camera>& cameras,
                         const std::function<void(std::size_t, const Image&, const FrameStats&)>& sink);

  private:
    struct Pipes;
    const LightField& m_light_field;
    RenderOptions m_options;
    WorkerPool& m_pool;
    TileLayout m_layout;
    std::vector<std::vector<int>> m_assignment;
    std::unique_ptr<Pipes> m_pipes;
};

} // namespace lumigraph
