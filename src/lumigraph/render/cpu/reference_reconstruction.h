// SPDX-License-Identifier: MIT
// The naive per-ray reconstruction in double precision: the oracle the fast methods are tested against.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/slab_rule.h"

#include <algorithm>
#include <array>
#include <optional>

namespace lumigraph {

/// RGBA in 0..255 (not rounded).
using Color4 = std::array<double, 4>;

/// The four samples around continuous sample indices (mu, nu) of a node image of `g` (clamped to the image) as
/// offsets into it, and their bilinear weights, in the order (j0, l0), (j1, l0), (j0, l1), (j1, l1).
struct BilinearTaps {
    std::size_t at[4];
    double weight[4];
};
/// (Inline: the depth path takes dozens per ray. The index is clamped to [0, n - 1] first, so truncation is floor.)
inline BilinearTaps bilinear_taps(const SlabGeometry& g, double mu, double nu) {
    mu = std::clamp(mu, 0.0, double(g.nu - 1));
    nu = std::clamp(nu, 0.0, double(g.nv - 1));
    const int j0 = int(mu), l0 = int(nu);
    const int j1 = std::min(j0 + 1, g.nu - 1), l1 = std::min(l0 + 1, g.nv - 1);
    const double fu = mu - j0, fv = nu - l0;
    return {{std::size_t(l0) * g.nu + j0, std::size_t(l0) * g.nu + j1, std::size_t(l1) * g.nu + j0,
             std::size_t(l1) * g.nu + j1},
            {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv}};
}

/// Node image (i, k) of `slab` bilinearly at continuous sample indices (mu, nu), clamped to the image.
Color4 bilinear_uv(const Slab& slab, int i, int k, double mu, double nu);

/// The plain reconstruction of the ray that meets `slab` at `hit`: the basis nodes of its ST point, each image
/// bilinearly at the ray's own UV point.
Color4 shade_plain(const Slab& slab, Basis basis, const SlabHit& hit);

/// Sum over ST nodes of B(sigma - i, tau - k) * bilinear_UV(node image, mu, nu), by the slab rule of slab_rule.h.
/// `eye` and `ray` in world space; nullopt where no slab covers the ray. With a lens (camera.h: focal_plane_z,
/// aperture not both 0) the weights are aperture_kernel.h's and node (i, k) reads its image at uv_for_node
/// (focal_surface.h) of the ray's point on the focal plane; coverage is the slab rule's as without one.
std::optional<Color4> reconstruct_ray(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray,
                                      double focal_plane_z = 0, double aperture = 0);

/// A reconstructed colour rounded to RGBA8 (each channel to nearest, clamped); `background` where there is none.
Rgba8 rounded_rgba8(const std::optional<Color4>& colour, Rgba8 background);

/// Every pixel of `camera` (and its lens) through reconstruct_ray, rounded to RGBA8; uncovered pixels get `background`.
Image reconstruct_reference(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background = {});

} // namespace lumigraph
