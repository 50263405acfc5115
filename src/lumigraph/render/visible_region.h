// SPDX-License-Identifier: MIT
// The part of a slab's ST plane a frame can see: sw reconstructs its intermediate over it, gl draws the tile pieces
// over it.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/slab.h"

namespace lumigraph {

/// The ST region (slab space) that can contribute to the film of `c` (slab space; eye_beyond_st must hold): the
/// intersection of the ST extent, the UV extent projected onto the ST plane through the eye, and the bounding box of
/// the rays through the film rectangle shrunk by `inset` pixels on every side (0: the film's edges, 0.5: the corner
/// pixel centres) where all four corner rays reach the plane. x0 > x1 or y0 > y1 when nothing can contribute.
/// Where the rays through the corner pixel positions of `c`'s film shrunk by `inset` pixels ((inset, inset), then
/// counter-clockwise in pixel order) meet the plane z = `z` (slab space), as (x, y); false where a corner ray does not
/// reach it (the footprint is unbounded). The four points bound the film's footprint on the plane, a convex
/// quadrilateral.
bool film_corners_on_plane(const Camera& c, double z, double inset, double out[4][2]);

Rect visible_st_region(const SlabGeometry& g, const Camera& c, double inset);

/// The same on the UV plane, for any eye that eye_can_see_slab allows: the intersection of the UV extent, the ST
/// extent seen through the eye on the UV plane (all of it or nothing when the eye lies on the ST plane), and the
/// bounding box of the rays through the film rectangle shrunk by `inset` pixels where all four corner rays reach it.
Rect visible_uv_region(const SlabGeometry& g, const Camera& c, double inset);

} // namespace lumigraph
