// SPDX-License-Identifier: MIT
// The naive per-ray reconstruction in double precision: the oracle the fast methods are tested against.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"

#include <array>
#include <optional>

namespace lumigraph {

/// RGBA in 0..255 (not rounded).
using Color4 = std::array<double, 4>;

/// Sum over ST nodes of B(sigma - i, tau - k) * bilinear_UV(node image, mu, nu), by the slab rule of slab_rule.h.
/// `eye` and `ray` in world space; nullopt where no slab covers the ray. With a lens (camera.h: focal_plane_z,
/// aperture not both 0) the weights are aperture_kernel.h's and node (i, k) reads its image at uv_for_node
/// (focal_surface.h) of the ray's point on the focal plane; coverage is the slab rule's as without one.
std::optional<Color4> reconstruct_ray(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray,
                                      double focal_plane_z = 0, double aperture = 0);

/// Every pixel of `camera` (and its lens) through reconstruct_ray, rounded to RGBA8; uncovered pixels get `background`.
Image reconstruct_reference(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background = {});

} // namespace lumigraph
