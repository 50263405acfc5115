// SPDX-License-Identifier: MIT
// Ground-truth images of procedural scenes, ray traced with the same sampling as synthesized light fields.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/synth/scene.h"

namespace lumigraph {

/// The scene seen by `camera` (world space): pixel (x, y) is scene.trace(camera.eye, camera.ray_direction(x + 0.5,
/// y + 0.5)), one ray per pixel, row 0 the bottom. Parallel over rows on `pool`; throws lumigraph::Error if the camera
/// is degenerate.
Image render_truth(const Scene& scene, const Camera& camera, WorkerPool& pool);

} // namespace lumigraph
