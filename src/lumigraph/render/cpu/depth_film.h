// SPDX-License-Identifier: MIT
// The depth path's per-pixel part for an object-order method: each film pixel's slab, ray and depth, found once on
// the CPU so that the per-node draws need only their own node's images (gl --depth stored, docs/depth.md).
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"

#include <cstdint>
#include <vector>

namespace lumigraph {

/// Row 0 at the bottom, as the camera's pixels. Four floats a pixel in each plane.
struct DepthFilm {
    int width = 0, height = 0;
    /// sigma, tau, mu, nu of the pixel's ray in its slab (the slab rule's hit, rounded to float).
    std::vector<float> ray;
    /// ray_depth's z, front_z and front_weight, then the slab's index (-1: no slab covers the pixel).
    std::vector<float> depth;
    std::int64_t covered = 0; ///< pixels some slab covers
    std::int64_t voted = 0;   ///< of those, the rays whose depth needed the vote of the nodes around
};

/// The film of `camera` over `lf`, by the slab rule and detail::depths_of_hits (ray_depth's bits before rounding; the
/// vote of depth_corrected_reconstruction.h with `vote_radius`), rows spread over the pool's workers.
DepthFilm depth_film(const LightField& lf, int vote_radius, const Camera& camera, WorkerPool& pool);

} // namespace lumigraph
