// SPDX-License-Identifier: MIT
// Per-frame set-up of the image-order method: the ray/two-plane mapping made linear in the film coordinates.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/slab_ray_setup.h"

#include <cstdint>
#include <vector>

namespace lumigraph::detail {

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
    std::vector<SlabRaySetup> slabs;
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
