// SPDX-License-Identifier: MIT
// `sw`: shear-warp reconstruction (paper 4.1, figure 6): reconstruct on the ST plane, then warp once to the film.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/method_spec.h"
#include "lumigraph/render/renderer.h"

#include <vector>

namespace lumigraph {

/// sw's description, options ("sw-scale", "windows"), layer ("intermediate") and factory.
MethodSpec sw_method();

/// Counters: "intermediate_ms" (set-up and reconstruction on the ST plane), "warp_ms", "intermediate_texels" (every
/// slab), "blocks" (tiles and film blocks), "simd_vectors" (both phases), "windowed_vectors".
class SwRenderer final : public Renderer {
  public:
    /// Intermediate tile size in texels (the unit of the reconstruction's work queue).
    static constexpr int tile_width = 64, tile_height = 16;
    /// Film-plane block size in pixels (the unit of the warp's work queue), as rt.
    static constexpr int block_width = detail::sw_film_block_width, block_height = detail::sw_film_block_height;

    /// `light_field` and `pool` must outlive the renderer. Throws lumigraph::Error on a bad option ("sw-scale" outside
    /// [1/16, 16]) or a slab too large for 32-bit gather indices.
    SwRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool);
    /// The same with each slab's detail::slab_contrast given (a light field whose samples are decoded on demand,
    /// render/decoded/: not all of them are there to measure).
    SwRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool,
               std::vector<SlabContrast> contrasts);

    const char* method() const override { return "sw"; }
    FrameStats render(const Camera& camera, Image& out) override;
    std::vector<SumImage> render_sums(const Camera& camera, FrameStats& stats) override;
    std::int64_t finish_sums(const Camera& camera, std::vector<Image>& resolved, std::int64_t resolved_covered,
                             Image& out) override;
    /// "intermediate": the last frame's sheared image on the ST plane of the first slab that had one (paper 7a).
    const Image* layer(std::string_view name) const override;

  private:
    struct Phases;
    /// The frame set-up and the reconstruction of every intermediate, into m_intermediates or, given `sums`, into
    /// fixed-point sums there.
    Phases reconstruct(const Camera& camera, std::vector<SumImage>* sums);
    /// The warp of p's intermediates onto `out`, and the frame's statistics.
    FrameStats warp(const Camera& camera, Phases& p, Image& out);

    const LightField& m_light_field;
    RenderOptions m_options;
    double m_scale = 1;
    std::vector<SlabContrast> m_contrasts; ///< detail::slab_contrast of each slab
    bool m_texel_windows = true;
    WorkerPool& m_pool;
    std::vector<Image> m_intermediates; ///< one per slab, reused across frames
    int m_shown = -1;                   ///< slab whose intermediate layer("intermediate") returns, -1 if none
};

} // namespace lumigraph
