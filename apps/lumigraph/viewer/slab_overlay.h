// SPDX-License-Identifier: MIT
// The slab overlay: each slab's ST and UV rectangles and ST node grid, projected through the camera onto its film.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/light_field.h"

#include <vector>

namespace lumigraph::viewer {

/// A segment in film pixels (x right, y up, (0,0) the film's lower-left corner); `kind` 0 = ST rectangle,
/// 1 = UV rectangle, 2 = ST node grid line.
struct OverlaySegment {
    double x0, y0, x1, y1;
    int kind;
};

/// The segments of every slab of `light_field` seen by `camera`; a segment with an end behind the eye is left out.
std::vector<OverlaySegment> slab_overlay(const LightField& light_field, const Camera& camera);

} // namespace lumigraph::viewer
