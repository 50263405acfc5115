// SPDX-License-Identifier: MIT
// Where a slab's depth maps came from: exact surfaces (ray-traced) or an estimate from the light field itself. The
// depth path's vote reaches further by default over exact maps (RenderOptions::depth_vote_radius).
#pragma once

#include <optional>
#include <string_view>

namespace lumigraph {

enum class DepthOrigin {
    unknown,    ///< not recorded (files written before the origin was, or by other tools)
    ray_traced, ///< the exact depth of every sample (`synth --depth`)
    estimated,  ///< estimated from the samples (`lumigraph depth`, `evaluate --depth estimate`)
};

/// The container's name of `origin` (the depth dataset's "origin" attribute): "unknown", "ray-traced", "estimated".
const char* depth_origin_name(DepthOrigin origin);
/// The origin named `name`, or nothing for a name that is none of depth_origin_name's.
std::optional<DepthOrigin> parse_depth_origin(std::string_view name);

} // namespace lumigraph
