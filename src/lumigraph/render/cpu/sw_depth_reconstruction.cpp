// SPDX-License-Identifier: MIT
// sw's intermediate with depth correction: each texel is the depth-corrected reconstruction of the ray from the eye
// through its UV point (depth_corrected_reconstruction.h), a row of them at a time in SIMD lanes (depth_lanes.h).
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/cpu/depth_lanes.h"
#include "lumigraph/render/cpu/sw_frame.h"

#include <algorithm>
#include <vector>

namespace lumigraph::detail {

FetchCounts sw_reconstruct_block_with_depth(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1) {
    const Slab& s = frame.depth_maps->slab(slab);
    const SlabGeometry& g = s.geometry();
    const SwSlabSetup& w = frame.slabs[std::size_t(slab)];
    const Vec3& e = w.eye;
    const double f = (e.z - g.st_z) / e.z; // a texel's ray crosses the ST plane at E + f (U - E)
    std::vector<SlabHit> hits(std::size_t(std::max(x1 - x0, 0)));
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            // The ray through the texel's UV point; its ST crossing clamped to the node grid, as the plain kernel
            // clamps sigma and tau for the margin.
            const double ux = w.origin_x + x * w.pitch_x, uy = w.origin_y + y * w.pitch_y;
            SlabHit& hit = hits[std::size_t(x - x0)];
            hit.sigma = std::clamp(g.sigma_of(e.x + f * (ux - e.x)), 0.0, double(g.ns - 1));
            hit.tau = std::clamp(g.tau_of(e.y + f * (uy - e.y)), 0.0, double(g.nt - 1));
            hit.mu = g.mu_of(ux);
            hit.nu = g.nu_of(uy);
        }
        // The row's texels together: SIMD lanes where they can (depth_lanes.h), the bits of shade_with_depth.
        shade_hits_with_depth(s, frame.rt.basis, frame.vote_radius, hits.data(), int(hits.size()),
                              w.pixels + std::size_t(y) * std::size_t(w.width) + std::size_t(x0));
    }
    return {};
}

} // namespace lumigraph::detail
