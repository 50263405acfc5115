// SPDX-License-Identifier: MIT
// The per-frame ray set-up of one slab, shared by every method: rt's and sw's kernels read it, gl feeds its shader
// uniforms from it, so all of them see the same float ray and the same continuous indices per pixel.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/slab.h"

#include <cstdint>

namespace lumigraph {

/// One slab's mapping for one frame. The slab-space ray through pixel centre (x, y) is R = r0 + x*dx + y*dy, and with
/// q = R.x/R.z, p = R.y/R.z the four continuous indices are affine in q and p (paper 4.1: N.E is constant in a frame
/// and N.R is shared by both planes): sigma = sigma_a + sigma_b q, mu = mu_a + mu_b q, tau and nu likewise in p.
struct SlabRaySetup {
    const std::uint32_t* texels = nullptr; ///< the slab's samples, RGBA8 as little-endian words (CPU methods)
    /// [k * ns + i]: 0 where node (i, k) is not this renderer's (its texels are zero; NodeShare), or null for all
    /// nodes. Only lets the kernels skip work: a skipped node would have added zero.
    const std::uint8_t* owned = nullptr;
    /// Share slabs (Slab::share): texel offset of node image (i, k) at [k * ns + i], below 2^31; null: dense, node n
    /// at n * node_texels.
    const std::int32_t* node_base = nullptr;
    /// Share slabs: the zero image's texel offset (Slab::zero_image_texel), which the nodes that are not this
    /// renderer's read; a gather whose every active lane reads it adds zero and is skipped. -1: none.
    std::int32_t zero_texel = -1;
    float r0[3] = {}, dx[3] = {}, dy[3] = {};
    float sigma_a = 0, sigma_b = 0, tau_a = 0, tau_b = 0;
    float mu_a = 0, mu_b = 0, nu_a = 0, nu_b = 0;
    int ns = 0, nt = 0;           ///< ST node counts
    int nu = 0, nv = 0;           ///< UV sample counts (not the continuous index nu)
    std::int32_t node_texels = 0; ///< texels per node image
    bool eye_can_see = false;     ///< the slab can cover rays from this eye at all (slab_rule.h: eye_can_see_slab)

    /// The camera's lens (camera.h), set when its focal plane or aperture is not 0; the kernels then take the per-node
    /// path (lens_sums-inl.h): the weights of aperture_kernel.h with widening `aperture_scale`, and node (i, k) reads
    /// its image at mu_i = lens_mu_a + lens_mu_b mu + lens_mu_node i, nu_k likewise, mu and nu the ray's own UV indices
    /// above: focal_plane_indices (focal_surface.h) with q and p written through mu and nu. gl's shader reads the same.
    bool lens = false;
    float aperture_scale = 1;
    float lens_mu_a = 0, lens_mu_b = 1, lens_mu_node = 0;
    float lens_nu_a = 0, lens_nu_b = 1, lens_nu_node = 0;
};

/// The set-up of slab `g` for `world_camera` and its lens (texels left null). Throws lumigraph::Error if the camera's
/// focal plane lies on the slab's ST plane (focal_surface.h: focal_plane_usable).
SlabRaySetup make_slab_ray_setup(const SlabGeometry& g, const Camera& world_camera);

} // namespace lumigraph
