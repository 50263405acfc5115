// SPDX-License-Identifier: MIT
// Depth-corrected reconstruction (Gortler et al. 1996, section 3.4 in spirit): each ray gets a depth from the slab's
// stored depth maps, and each ST node's UV lookup follows the line from that node through the ray's point at that
// depth.
#pragma once

#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/slab_rule.h"

namespace lumigraph {

/// reconstruct_ray with depth correction: the basis nodes of the ray's ST point, each looked up bilinearly at the UV
/// crossing of the line from the node through the ray's point at its depth proxy. The proxy: each of the four nodes
/// around the ray's ST point looks for a fixed point of its depth map along the ray (start at the depth it sees at
/// the ray's UV point, then look its map up where the line from it through the ray's point at the current depth meets
/// the UV plane, up to three times; kept where the map then agrees to 0.03 st_z); the ray meets the surface nearest
/// the eye first, so the largest such z wins; without any, the nearest node's depth at the ray's UV point; 0 (the UV
/// plane) where that is unknown. A node whose own depth map there sees a surface clearly nearer to it than the proxy
/// (occluded from it) gets its weight cut to 1/64; the weights are renormalised to sum to one. Slabs without depth
/// give reconstruct_ray's result.
std::optional<Color4> reconstruct_ray_with_depth(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray);

/// Every pixel of `camera` through reconstruct_ray_with_depth (the oracle of rt --depth stored), rounded to RGBA8.
Image reconstruct_reference_with_depth(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background = {});

/// Pixels [x0, x1) x [y0, y1) of `camera` through reconstruct_ray_with_depth into `out` (RGBA8 words, camera.width per
/// row, row 0 at the bottom); returns how many some slab covered. rt's depth path, one film block at a time.
std::int64_t reconstruct_block_with_depth(const LightField& lf, Basis basis, const Camera& camera,
                                          std::uint32_t background, int x0, int x1, int y0, int y1, std::uint32_t* out);

} // namespace lumigraph
