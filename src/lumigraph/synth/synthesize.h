// SPDX-License-Identifier: MIT
// Ray-traced synthesis of a light field from a procedural scene: one pinhole image per ST node.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/synth/scene.h"

#include <functional>
#include <vector>

namespace lumigraph {

/// The world-space pinhole camera at ST node (i, k) whose pixel centres are the UV samples: eye = node position,
/// film_origin = (u0, v0, 0), film_x = (du, 0, 0), film_y = (0, dv, 0) in slab space, all mapped by world_from_slab;
/// width nu, height nv. Pixel (j, l) of it sees sample L[k][i][l][j] (DESIGN.md 1).
Camera node_camera(const SlabGeometry& geometry, int i, int k);

/// Traces every sample of every slab: sample (j, l) of node (i, k) is scene.trace(eye, ray_direction(j+0.5, l+0.5))
/// of node_camera(geometry, i, k), i.e. the ray from the node's world position through the UV sample's world
/// position (up to rounding), one ray per sample. Parallel over nodes on `pool` with a guided queue; the result does
/// not depend on the thread count. `progress(fraction)` is called from the calling thread only. Throws
/// lumigraph::Error if a geometry is invalid or there are not 1..6 slabs.
/// With `with_depth`, every slab also gets its depth map (Slab::depth): the slab-space z of each sample's first hit,
/// NaN where the ray misses.
LightField synthesize_light_field(const Scene& scene, const std::vector<SlabGeometry>& geometries, WorkerPool& pool,
                                  const std::function<void(double fraction)>& progress = {}, bool with_depth = false);

/// Fills one node image (nv rows of nu samples, row 0 at v0) as synthesize_light_field does, and where `depth` is
/// not null its depth map (nv rows of nu floats).
void synthesize_node_image(const Scene& scene, const SlabGeometry& geometry, int i, int k, Rgba8* samples,
                           float* depth = nullptr);

} // namespace lumigraph
