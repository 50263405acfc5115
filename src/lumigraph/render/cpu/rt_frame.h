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
    /// The total of every worker's counts.
    static FetchCounts sum(const std::vector<FetchCounts>& per_worker) {
        FetchCounts all;
        for (const FetchCounts& c : per_worker) all += c;
        return all;
    }
};

struct RtFrame {
    std::vector<SlabRaySetup> slabs;
    Basis basis = Basis::bilinear;
    std::uint32_t background = 0;
    int width = 0, height = 0;
    bool texel_windows = true; ///< fetch by windows where a vector fits one (node_sums-inl.h); false: always gather
    std::vector<std::vector<std::int32_t>> node_bases; ///< share slabs' node offsets (slabs[n].node_base points here)
};

/// Builds the frame set-up of `camera` (world space) for every slab of `lf`.
RtFrame make_rt_frame(const LightField& lf, const Camera& camera, Basis basis, std::uint32_t background);

/// Reconstructs pixels [x0, x1) x [y0, y1) into `out` (frame.width words per row, row 0 at the bottom).
FetchCounts rt_render_block(const RtFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out);

/// The same pixels as fixed-point sums over the nodes of every slab: row y of `sums` (2 * frame.width words) holds the
/// planes R|B and G|A (two 16-bit sums per word, 1/128 level per unit; zero where no slab covers a pixel), row y of
/// `coverage` (frame.width bytes) 1 or 0. Sums over disjoint node sets add exactly; pack_q15_sums turns the total
/// into rt's RGBA8.
FetchCounts rt_sum_block(const RtFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* sums,
                         std::uint8_t* coverage);

/// RGBA8 words (rounded to nearest, saturated) of `count` R|B and G|A sums, as the rt and sw kernels pack their own.
void pack_q15_sums(const std::uint32_t* rb, const std::uint32_t* ga, int count, std::uint32_t* out);

/// Name of the SIMD target rt_render_block dispatches to on this CPU.
const char* rt_simd_target();

} // namespace lumigraph::detail
