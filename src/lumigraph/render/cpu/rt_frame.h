// SPDX-License-Identifier: MIT
// Per-frame set-up of the image-order method: the ray/two-plane mapping made linear in the film coordinates.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"

#include <cstdint>
#include <vector>

namespace lumigraph::detail {

/// One slab's mapping for one frame. The slab-space ray through pixel centre (x, y) is R = r0 + x*dx + y*dy, and with
/// q = R.x/R.z, p = R.y/R.z the four continuous indices are affine in q and p (paper 4.1: N.E is constant in a frame and
/// N.R is shared by both planes): sigma = sigma_a + sigma_b q, mu = mu_a + mu_b q, tau and nu likewise in p.
struct RtSlabSetup {
    const std::uint32_t* texels = nullptr; ///< the slab's samples, RGBA8 as little-endian words
    float r0[3] = {}, dx[3] = {}, dy[3] = {};
    float sigma_a = 0, sigma_b = 0, tau_a = 0, tau_b = 0;
    float mu_a = 0, mu_b = 0, nu_a = 0, nu_b = 0;
    int ns = 0, nt = 0, nu = 0, nv = 0;
    std::int32_t node_texels = 0; ///< texels per node image
    bool eye_beyond_st = false;   ///< the slab can cover rays from this eye at all
};

/// What a block's SIMD vectors did: how many full vectors there were, how many of them fetched by windows, and how
/// many of the block's pixels some slab covered (film passes only).
struct FetchCounts {
    std::int64_t vectors = 0, windowed = 0, covered = 0;
    FetchCounts& operator+=(const FetchCounts& o) {
        vectors += o.vectors;
        windowed += o.windowed;
        covered += o.covered;
        return *this;
    }
};

struct RtFrame {
    std::vector<RtSlabSetup> slabs;
    Basis basis = Basis::bilinear;
    std::uint32_t background = 0;
    int width = 0, height = 0;
    bool texel_windows = true; ///< fetch by windows where a vector fits one (node_sums-inl.h); false: always gather
};

/// Builds the frame set-up of `camera` (world space) for every slab of `lf`.
RtFrame make_rt_frame(const LightField& lf, const Camera& camera, Basis basis, std::uint32_t background);

/// Reconstructs pixels [x0, x1) x [y0, y1) into `out` (frame.width words per row, row 0 at the bottom).
FetchCounts rt_render_block(const RtFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out);

/// Name of the SIMD target rt_render_block dispatches to on this CPU.
const char* rt_simd_target();

} // namespace lumigraph::detail
