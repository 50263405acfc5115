// SPDX-License-Identifier: MIT
// Deterministic camera paths that stay inside a slab's viewing region (orbit, wobble), in world space.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/slab.h"

#include <optional>
#include <string_view>
#include <vector>

namespace lumigraph {

enum class PathKind { orbit, wobble };
std::optional<PathKind> parse_path_kind(std::string_view name);

/// Most cameras a path may have.
inline constexpr int max_path_frames = 1000000;

/// `frames` cameras looking at the centre of `slab`'s UV square from the distance that frames it in `fov_deg`.
/// The eye stays within the radius around the slab's axis from which every ray through the UV square meets the ST
/// square: |E.xy - c_st| * d / E.z + h_uv * (1 - d / E.z) <= h_st per axis (slab space), with a 20% margin.
/// orbit: a circle at 80% of that radius. wobble: radius, angle and look-at point vary smoothly and irregularly
/// (incommensurate sines), like a user dragging the view. The path is closed: frame N would equal frame 0.
std::vector<Camera> make_camera_path(PathKind kind, const SlabGeometry& slab, int frames, int width, int height,
                                     double fov_deg);

} // namespace lumigraph
