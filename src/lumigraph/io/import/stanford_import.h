// SPDX-License-Identifier: MIT
// The Stanford light field archive: rectified gantry images out_RR_CC_Y_X[_].png|jpg, positions from the names.
#pragma once

#include "lumigraph/io/import/camera_grid.h"

#include <optional>
#include <string>

namespace lumigraph {

/// The archive's images carry no intrinsics, so two numbers set the depth scale of the imported slab (views from
/// the camera plane, as in held-out evaluation, depend on neither).
struct StanfordOptions {
    /// Horizontal field of view of every rectified image, degrees: the UV rectangle's width is
    /// 2 * distance * tan(fov / 2).
    double fov_deg = 40;
    /// Camera plane -> reference plane distance in the names' units; <= 0 picks 3x the camera grid's width.
    double distance = 0;
};

/// Parsed name out_RR_CC_Y_X.ext or out_RR_CC_Y_X_.ext; nullopt if `name` is not one.
struct StanfordName {
    int row = 0, col = 0;
    double y = 0, x = 0;
};
std::optional<StanfordName> parse_stanford_name(const std::string& name);

/// Reads the folder's names. ST: s = X and t = -Y in the names' units: the parallax in the images shows that the
/// names' X grows towards the images' right and Y towards their bottom (docs/importers.md). Nodes follow s and t
/// (for Lego Knights i = 16 - column, k = row); positions are snapped to the least-squares regular grid, the
/// deviations reported in the grid. UV: centred on the grid's centre. Throws lumigraph::Error naming the folder or
/// file: empty folder, unparseable image name, missing or duplicate (row, col).
CameraGrid scan_stanford(const std::string& folder, const StanfordOptions& options = {});

} // namespace lumigraph
