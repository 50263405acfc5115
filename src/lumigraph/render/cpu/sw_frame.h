// SPDX-License-Identifier: MIT
// Per-frame set-up of the shear-warp method: the sheared intermediate grid on each slab's ST plane and its warp.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/renderer.h"
#include "lumigraph/render/slab_contrast.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumigraph::detail {

/// Intermediate texels reconstructed beyond the contributing region on every side, so that the bilinear warp of a
/// film pixel at the region's edge finds both of its neighbours (reconstructed with indices clamped to the grid).
inline constexpr int sw_margin_texels = 2;

/// Grid texels each constant-basis piece reaches beyond its node's cell on either side (SwSlabSetup).
inline constexpr int sw_piece_margin_texels = 1;

/// Film block size of the warp, in pixels (the unit of its work queue; the separable warp's tables hold one row).
inline constexpr int sw_film_block_width = 64, sw_film_block_height = 16;

/// The most texels per UV sample the resolution rule asks for on an axis (--sw-scale multiplies past it).
inline constexpr double sw_max_texels_per_sample = 4;

/// Largest intermediate side; a finer request (huge --sw-scale) widens the pitch to fit.
inline constexpr int sw_max_intermediate_side = 8192;

/// One slab's intermediate image for one frame, on the slab's UV plane. Texel (i, j) sits at (origin_x + i * pitch_x,
/// origin_y + j * pitch_y) on the UV plane (slab space); the line from the eye through it meets the ST plane at a point
/// that is affine in (i, j) too (a uniform scale about the eye's projection, negative with the eye between the planes,
/// zero with the eye on the ST plane), so all four continuous indices are affine: sigma = sigma_a + sigma_b i,
/// mu = mu_a + mu_b i, and tau, nu likewise in j. No division, no coverage test.
struct SwSlabSetup {
    Rect region;                       ///< UV region that can contribute (slab space, before the margin)
    int width = 0, height = 0;         ///< intermediate texels; 0 when the slab cannot cover any pixel this frame
    double origin_x = 0, origin_y = 0; ///< UV position of texel (0, 0)
    double pitch_x = 0, pitch_y = 0;   ///< UV distance between neighbouring texels
    Vec3 eye{};                        ///< the eye in slab space (texel (i, j)'s ray runs from it through its UV point)
    float sigma_a = 0, sigma_b = 0, tau_a = 0, tau_b = 0;
    float mu_a = 0, mu_b = 0, nu_a = 0, nu_b = 0;
    /// The warp: grid column gx = gx_a + gx_b q and row gy = gy_a + gy_b p of a film pixel's ray (q = R.x / R.z,
    /// p = R.y / R.z, as rt computes them). Taken from q rather than sigma: with the eye near the ST plane sigma's
    /// float rounding is many texels wide.
    float gx_a = 0, gx_b = 0, gy_a = 0, gy_b = 0;
    /// Constant basis only: the intermediate is cut into pieces, one per node column (row) whose cell the region
    /// meets, each reconstructed with its own node alone over the cell plus sw_piece_margin_texels, so that the warp
    /// never blends across a cell boundary. Stored column c holds grid column c - column_offset[m] of node column
    /// m's piece, reconstructed at column_sigma[c] (= m) and column_mu[c]; rows likewise. Empty for other bases, and
    /// for the constant basis under depth correction or through a lens with a widened kernel.
    std::vector<float> column_sigma, column_mu, row_tau, row_nu;
    std::vector<std::int32_t> column_offset, row_offset; ///< per node column (ns) and row (nt)
    /// Per grid row j, the columns [row_begin[j], row_end[j]) that the warp can read: those within reach of the film's
    /// footprint on the UV plane (its corner pixels' rays), sw_margin_texels beyond it. The others hold the background
    /// (pixels) or zero (sums), not reconstructed: a rolled or oblique film's footprint fills only part of its bounding
    /// box. Empty: every column of every row (the constant basis's pieces, a corner ray that misses the UV plane).
    std::vector<std::int32_t> row_begin, row_end;
    std::uint32_t* pixels = nullptr; ///< width * height RGBA8 words, row 0 at the lowest t; set by the renderer
    /// Where set, the reconstruction writes fixed-point sums here instead of pixels (distributed rendering): row j
    /// holds the planes R|B and G|A (rt_sum_block's form), width words each. The warp always reads pixels.
    std::uint32_t* sums = nullptr;
};

/// The texels that the reconstruction fills (the rows' spans; every texel without them).
std::int64_t reconstructed_texels(const SwSlabSetup& w);

struct SwFrame {
    RtFrame rt; ///< per-slab ray set-up: the warp decides coverage and the slab exactly as rt does
    std::vector<SwSlabSetup> slabs;
    /// Where set (render --depth stored), every texel is the depth-corrected reconstruction of its ray from this light
    /// field's depth maps (depth_corrected_reconstruction.h, a row of texels at a time in SIMD lanes, no pieces); the
    /// warp is unchanged.
    const LightField* depth_maps = nullptr;
    int vote_radius = default_depth_vote_radius; ///< with depth_maps: RenderOptions::depth_vote_radius
};

/// How much a slab's neighbouring node images differ: the RMS over RGB channels, over pairs of nodes next to each other
/// along s or t and over their samples (a regular subset of at most about a million pairs), in levels. The ST
/// reconstruction between two nodes blends them, so the intermediate's error between its texels grows with this
/// times the ST step per texel (docs/architecture.md, "sw").
double node_contrast(const Slab& slab);
/// The same with sample n of node (i, k) given by `sample_at(i, k, n)` (a compressed slab's samples decoded one by
/// one): the same sums in the same order, so the same value as node_contrast of the decoded slab.
template <class SampleAt> double node_contrast_of(const SlabGeometry& g, SampleAt&& sample_at);
/// The step between the samples node_contrast reads of each node image (odd, so it does not alias with rows).
std::size_t node_contrast_stride(const SlabGeometry& g);

template <class SampleAt> double node_contrast_of(const SlabGeometry& g, SampleAt&& sample_at) {
    const std::size_t pixels = g.node_pixels();
    const std::size_t pairs = std::size_t(g.ns - 1) * g.nt + std::size_t(g.nt - 1) * g.ns;
    if (pairs == 0 || pixels == 0) return 0;
    const std::size_t stride = node_contrast_stride(g);
    double sum = 0;
    std::size_t count = 0;
    auto add = [&](int i0, int k0, int i1, int k1) {
        for (std::size_t n = 0; n < pixels; n += stride) {
            const Rgba8 a = sample_at(i0, k0, n), b = sample_at(i1, k1, n);
            const double dr = double(a.r) - b.r, dg = double(a.g) - b.g, db = double(a.b) - b.b;
            sum += dr * dr + dg * dg + db * db;
            ++count;
        }
    };
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            if (i + 1 < g.ns) add(i, k, i + 1, k);
            if (k + 1 < g.nt) add(i, k, i, k + 1);
        }
    return count ? std::sqrt(sum / (3.0 * double(count))) : 0.0;
}

/// The samples node_contrast reads: the same regular subset of every node image, node after node ([k][i][m]). Where a
/// slab holds only some nodes (zeros at the others), the subsets of disjoint shares combine by bitwise or.
std::vector<Rgba8> node_contrast_samples(const Slab& slab);
/// node_contrast from the subsets of node_contrast_samples: the same value, bit for bit.
double node_contrast_of_samples(const SlabGeometry& g, const std::vector<Rgba8>& samples);

/// The sum over node images, RGB channels and the samples node_contrast reads of the squared second differences
/// I[j - 1] - 2 I[j] + I[j + 1] along u and along v (where the three lie in the image), with sample n of node (i, k)
/// given by `sample_at(i, k, n)`. An integer, so the sums of disjoint shares of the nodes (zeros elsewhere) add up to
/// the whole slab's exactly, in any order.
template <class SampleAt> std::uint64_t uv_curvature_squares_of(const SlabGeometry& g, SampleAt&& sample_at);
std::uint64_t uv_curvature_squares(const Slab& slab);
/// The RMS second difference (levels) from uv_curvature_squares_of's sum: how curved the node images are along u
/// and v. Between two lookups that straddle a sample the bilinear UV reconstruction has a kink that a linear blend
/// of the two misses by up to this times their distance in samples / 4.
double uv_curvature_of_squares(const SlabGeometry& g, std::uint64_t squares);

/// Both of sw's statistics of a whole slab.
SlabContrast slab_contrast(const Slab& slab);
/// The same with sample n of node (i, k) given by `sample_at(i, k, n)` (a compressed slab's samples decoded one by
/// one): the same value as slab_contrast of the decoded slab.
template <class SampleAt> SlabContrast slab_contrast_of(const SlabGeometry& g, SampleAt&& sample_at) {
    return {node_contrast_of(g, sample_at), uv_curvature_of_squares(g, uv_curvature_squares_of(g, sample_at))};
}

template <class SampleAt> std::uint64_t uv_curvature_squares_of(const SlabGeometry& g, SampleAt&& sample_at) {
    const std::size_t pixels = g.node_pixels(), stride = node_contrast_stride(g), nu = std::size_t(g.nu);
    std::uint64_t sum = 0;
    auto add = [&](Rgba8 a, Rgba8 b, Rgba8 c) {
        const auto second = [](int x, int y, int z) {
            const int d = x - 2 * y + z;
            return std::uint64_t(d * d);
        };
        sum += second(a.r, b.r, c.r) + second(a.g, b.g, c.g) + second(a.b, b.b, c.b);
    };
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            for (std::size_t n = 0; n < pixels; n += stride) {
                const Rgba8 here = sample_at(i, k, n);
                if (n % nu + 2 < nu) add(here, sample_at(i, k, n + 1), sample_at(i, k, n + 2));
                if (n + 2 * nu < pixels) add(here, sample_at(i, k, n + nu), sample_at(i, k, n + 2 * nu));
            }
    return sum;
}

/// Builds the frame set-up of `camera` (world space) for every slab of `lf`. `scale` multiplies the intermediate
/// resolution that the rule in docs/architecture.md ("sw") picks; `contrasts` holds slab_contrast of each slab (empty:
/// taken as 0, one texel per UV sample). `depth_corrected`: SwFrame::depth_maps is `lf`.
SwFrame make_sw_frame(const LightField& lf, const Camera& camera, Basis basis, std::uint32_t background, double scale,
                      const std::vector<SlabContrast>& contrasts = {}, bool depth_corrected = false);

/// Whether the warp may take film block [x0, x1) x [y0, y1) as wholly covered by the frame's one slab, with no test per
/// pixel. The rays' components are affine in the pixel position, so where R.z < 0 at the block's corners it is
/// negative all over the block, and each of the slab rule's indices (a + b R.x / R.z, ...) is a ratio of affine
/// functions whose denominator keeps its sign: its extremes over the block lie at the corners. Each corner's must lie
/// inside its range by a margin far above float rounding. False for several slabs and for the constant basis's pieces.
bool block_covered(const SwFrame& frame, int x0, int x1, int y0, int y1);

/// Reconstructs intermediate texels [x0, x1) x [y0, y1) of slab `slab` into frame.slabs[slab].pixels (or .sums).
FetchCounts sw_reconstruct_block(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1);
/// The same with depth correction (frame.depth_maps set; pixels only): double precision, SIMD lanes (depth_lanes.h).
FetchCounts sw_reconstruct_block_with_depth(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1);

/// Warps the intermediates onto film pixels [x0, x1) x [y0, y1) of `out` (frame.rt.width words per row).
FetchCounts sw_warp_block(const SwFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out);

/// Name of the SIMD target the sw kernels dispatch to on this CPU.
const char* sw_simd_target();

} // namespace lumigraph::detail
