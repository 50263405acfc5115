// SPDX-License-Identifier: MIT
// Depth-corrected reconstruction (Gortler et al. 1996, section 3.4 in spirit): each ray gets a depth from the slab's
// stored depth maps, and each ST node's UV lookup follows the line from that node through the ray's point at that
// depth.
#pragma once

#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/renderer.h"
#include "lumigraph/render/slab_rule.h"

#include <cstdint>
#include <vector>

namespace lumigraph {

/// The depth path's numbers, one copy for the per-ray code and its SIMD twin (render/cpu/depth_lanes.h).
namespace depth_rule {
/// Depth differences below this (slab space, as a fraction of st_z) are one surface.
inline constexpr double same_surface = 0.03;
/// A node's fixed-point iteration along the ray has converged when a step moves less than this (fraction of st_z)...
inline constexpr double fixed_point_tolerance = 1e-4;
/// ... within this many steps (then one more lookup checks the last depth to same_surface).
inline constexpr int fixed_point_steps = 3;
/// The weight of a node that sees a surface clearly nearer to it than the ray's is divided by this.
inline constexpr float occluded_weight_divisor = 64;
/// The depth that stands for a miss (a NaN sample): beyond what any depth map may hold (max_depth_behind_uv), so no
/// real surface is taken for one.
inline double far_z(const SlabGeometry& g) {
    return -10 * max_depth_behind_uv * g.st_z;
}
inline double far_limit(const SlabGeometry& g) {
    return -2 * max_depth_behind_uv * g.st_z;
}
/// Whether z stands for a miss.
inline bool is_far(const SlabGeometry& g, double z) {
    return z < far_limit(g);
}
} // namespace depth_rule

/// The surfaces a ray meets, as the depth maps place them: the nearest that is there, and where the nodes are divided
/// about an edge within a sample of the ray, the nearer surface with its share of the vote.
struct RayDepth {
    double z = 0;            ///< the surface the ray meets (depth_rule::far_z: a miss), or behind the edge
    double front_z = 0;      ///< the nearer surface of a divided vote
    double front_weight = 0; ///< its share of the vote, the rest z's; 0: no divided vote
};

/// reconstruct_ray with depth correction: the basis nodes of the ray's ST point, each looked up at the UV crossing of
/// the line from the node through the ray's point at its depth, over the samples of that surface only. The depth:
/// candidates are the four nodes around the ray's ST point's fixed points of their depth maps along the ray (start at
/// the depth a node sees at the ray's UV point, then look its map up where the line from it through the ray's point
/// at the current depth meets the UV plane, up to three times; kept where the map then agrees to 0.03 st_z) and those
/// start depths. The ray meets the nearest candidate (largest z) that a vote of the (2 vote_radius)^2 nodes around
/// (1 .. max_depth_vote_radius; each weighted by a tent of that radius, the share sharpened by it) finds there
/// (docs/depth.md), or where all eight agree (inside a surface) that one without a vote; where none wins, the best
/// supported one, or a miss (the samples of one) where that lost to a miss. Where the vote about an edge was split
/// (it lies within a sample), the colour is the expected one: each side's colour weighted by its share. A node
/// whose own depth map sees a surface clearly nearer to it than the ray's (occluded from it) gets its weight cut to
/// 1/64; the weights are renormalised to sum to one. Slabs without depth give reconstruct_ray's result.
std::optional<Color4> reconstruct_ray_with_depth(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray,
                                                 int vote_radius = default_depth_vote_radius);

/// The same for a ray already known to meet `slab` at `hit` (continuous indices; sigma and tau within the node grid):
/// the colour reconstruct_ray_with_depth gives when the slab rule picks `slab`; what rt's and sw's depth paths compute
/// for each of their rays, in SIMD lanes (detail::shade_hits_with_depth).
Color4 shade_with_depth(const Slab& slab, Basis basis, const SlabHit& hit, int vote_radius);

/// The depth shade_with_depth gives the ray (the candidates and their vote above); (0, 0, 0) for a slab without depth.
RayDepth ray_depth(const Slab& slab, const SlabHit& hit, int vote_radius);

/// Every pixel of `camera` through reconstruct_ray_with_depth (the oracle of rt --depth stored at the same radius;
/// RenderOptions' default resolves the radius by the depth maps' origin, this one takes it as given), rounded to RGBA8.
Image reconstruct_reference_with_depth(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background = {},
                                       int vote_radius = default_depth_vote_radius);

/// The rays of pixels [x0, x1) x [y0, y1) of `camera` that some slab covers, by the slab rule, grouped by slab: the
/// hits and the pixels' indices (y * camera.width + x) of each. `slab_cameras`: slab_camera of each slab.
struct BlockHits {
    std::vector<std::vector<SlabHit>> hits;
    std::vector<std::vector<std::int64_t>> pixels;
};
void block_hits(const LightField& lf, const std::vector<Camera>& slab_cameras, int x0, int x1, int y0, int y1,
                BlockHits& out);

/// Pixels [x0, x1) x [y0, y1) of `camera` into `out` (RGBA8 words, camera.width per row, row 0 at the bottom): the slab
/// rule per pixel, then each slab's rays through detail::shade_hits_with_depth (reconstruct_ray_with_depth's colour,
/// the slab cameras mapped once per block); returns how many some slab covered. rt's depth path, a film block at a
/// time.
std::int64_t reconstruct_block_with_depth(const LightField& lf, Basis basis, int vote_radius, const Camera& camera,
                                          std::uint32_t background, int x0, int x1, int y0, int y1, std::uint32_t* out);

} // namespace lumigraph
