// SPDX-License-Identifier: MIT
// The depth path many rays at a time, in SIMD lanes.
#pragma once

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/slab.h"
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/slab_rule.h"

#include <cstdint>

namespace lumigraph::detail {

/// pack_rgba(rounded_rgba8(shade_with_depth(slab, basis, hits[n], vote_radius), {})) for n < count, bit for bit, a
/// SIMD vector of rays at a time in double precision with the per-ray code's operations in its order. Returns how many
/// rays needed the vote (depth_proxy's candidates neither all on one surface nor all unknown).
int shade_hits_with_depth(const Slab& slab, Basis basis, int vote_radius, const SlabHit* hits, int count,
                          std::uint32_t* out);

/// ray_depth(slab, hits[n], vote_radius) for n < count, bit for bit, the same way (the depth an object-order method's
/// fragments take per pixel: gl's depth path). Returns how many rays needed the vote.
int depths_of_hits(const Slab& slab, int vote_radius, const SlabHit* hits, int count, RayDepth* out);

} // namespace lumigraph::detail
