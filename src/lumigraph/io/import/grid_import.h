// SPDX-License-Identifier: MIT
// The generic grid format: a folder of images plus grid.json (grid size, order, spacing, focal plane; rectified or
// parallel-axis views).
#pragma once

#include "lumigraph/io/import/camera_grid.h"

#include <string>

namespace lumigraph {

/// Name of the description file inside the folder.
inline constexpr const char* grid_description_name = "grid.json";

/// Reads `folder/grid.json` (documented in docs/importers.md):
///   {"columns": 9, "rows": 9, "spacing": [0.03, 0.03], "focal_plane_distance": 8.3, "fov_deg": 19.9,
///    "order": "row_major", "first": "top_left", "images": ["a.png", ...]}
/// `images` (optional; default: every .png/.jpg of the folder sorted by name) lists the views in `order`
/// ("row_major": columns vary fastest, or "column_major"), starting at the camera `first` ("top_left",
/// "bottom_left", "top_right", "bottom_right" as the images show the scene). Columns move with the images' x axis.
/// `spacing` is the camera step along columns and rows, `focal_plane_distance` the camera plane -> reference plane
/// distance, `fov_deg` the horizontal field of view of each rectified image (its footprint on the reference plane).
/// With `"rectified": false` (default true) the images are parallel-axis views, each centred on its own camera
/// (CameraGrid::parallel_axes): `focal_plane_distance` is refused and the optional `"focus_distance": D` names the
/// reference plane they are shifted onto (absent: estimated from the views); `fov_deg` is each camera's.
/// Throws lumigraph::Error naming grid.json and the field, or the offending image file.
CameraGrid scan_grid(const std::string& folder);

} // namespace lumigraph
