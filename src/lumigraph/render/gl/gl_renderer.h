// SPDX-License-Identifier: MIT
// `gl`: object-order reconstruction on the graphics pipeline (paper 4.2): pipes, tiled UV textures, compositing.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/method_spec.h"
#include "lumigraph/render/renderer.h"
#include "lumigraph/render/tiled/gl_options.h"
#include "lumigraph/render/tiled/tile_layout.h"

#include <chrono>
#include <memory>
#include <vector>

namespace lumigraph {

/// gl's description, options (GlOptions::specs) and factory.
MethodSpec gl_method();

/// `pipes` GL contexts, one thread each, each drawing the ST nodes dealt to it along a Hilbert curve through its own
/// texture cache; the pool's threads composite the partial images in strips. Any number of pipes and tiles gives the
/// same image bit for bit (docs/gl.md). Up to two frames in flight: frame n is composited while the pipes draw frame
/// n+1. Counters: the texel statistics (TexelStats: "used", "bound", "new", "old", "uploaded", megatexels).
/// With `--depth stored` (RenderOptions::depth) the depth path: the CPU finds each pixel's slab, ray and depth, the
/// pipes add each node's term of the depth-corrected reconstruction (whole node images as tiles: `tiles` must be 1).
/// Throws lumigraph::Error if no headless GL context can be made.
class GlRenderer final : public Renderer {
  public:
    /// `light_field` and `pool` must outlive the renderer.
    GlRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool);
    ~GlRenderer() override;

    const char* method() const override { return "gl"; }
    FrameStats render(const Camera& camera, Image& out) override;
    void submit(const Camera& camera) override;
    bool collect(Image& out, FrameStats& stats) override;
    std::size_t in_flight() const override;
    std::size_t max_in_flight() const override { return 2; }
    /// The q12 sums of the pipes' partial images (SumForm::q12), only the share's nodes drawn. No frame in flight.
    std::vector<SumImage> render_sums(const Camera& camera, FrameStats& stats) override;

  private:
    struct Pipes;
    /// A submitted frame: posted to the pipes, then read back (its partials valid until the pipes' next frame but
    /// one), then composited.
    struct Frame;
    /// submit(); `sums`: the pipes keep the weight apart from alpha (render_sums' planes).
    void submit_frame(const Camera& camera, bool sums);
    void wait_for_pipes(Frame& f);
    void composite(Frame& f);

    const LightField& m_light_field;
    Basis m_basis;
    Rgba8 m_background;
    GlOptions m_gl;
    WorkerPool& m_pool;
    TileLayout m_layout;
    std::vector<std::vector<int>> m_assignment;
    /// --depth stored: each frame's depth film made on the pool (render/cpu/depth_film.h) before the pipes draw it.
    bool m_depth = false;
    int m_vote_radius = default_depth_vote_radius; ///< RenderOptions::depth_vote_radius
    /// texture-filter with every sample opaque and no share: frames without a lens take one target, the weight in
    /// alpha.
    bool m_opaque = false;
    std::unique_ptr<Pipes> m_pipes;
    std::vector<Frame> m_frames; ///< oldest first, at most max_in_flight()
};

} // namespace lumigraph
