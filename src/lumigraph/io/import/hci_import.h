// SPDX-License-Identifier: MIT
// The HCI 4D light field benchmark: input_CamNNN.png and parameters.cfg (an off-axis camera grid).
#pragma once

#include "lumigraph/io/import/camera_grid.h"

#include <string>

namespace lumigraph {

/// The camera description of parameters.cfg (lengths in the cfg's units: mm and m).
struct HciParameters {
    double focal_length_mm = 0;
    double sensor_size_mm = 0; ///< along the image's larger side
    int resolution_x = 0, resolution_y = 0;
    int cams_x = 0, cams_y = 0;
    double baseline_mm = 0;
    double focus_distance_m = 0;
};

/// Parses `path` (INI: [section] then key = value). Throws lumigraph::Error naming the file, section, key and value
/// for a missing key or one that is not a positive finite number (integer where a count is expected).
HciParameters read_hci_parameters(const std::string& path);

/// Metric slab geometry: ST plane = camera plane at st_z = focus distance (m) above the UV plane, nodes one
/// baseline apart, centred on the centre camera; UV = the common footprint of the shifted sensors on the focus
/// plane, focus_distance * sensor / focal_length wide along the larger side, centred too. Cam000 is the top-left
/// camera as the images show the scene: column -> s (growing with the images' x), row 0 -> the largest t.
/// Files: input_CamNNN.png with NNN = cams_x * row + col.
CameraGrid scan_hci(const std::string& folder);

/// Disparity (pixels between adjacent views, the benchmark's convention) of a point at slab-space height z above
/// the UV plane, and its inverse. Positive disparity = in front of the focus plane (z > 0); zero = on the UV plane.
double hci_disparity_of_z(const HciParameters& p, double z);
double hci_z_of_disparity(const HciParameters& p, double disparity);

} // namespace lumigraph
