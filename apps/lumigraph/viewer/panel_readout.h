// SPDX-License-Identifier: MIT
// What the panel shows, as data: the viewer fills it each redraw, the panel draws it, `view --stats` writes the last.
#pragma once

#include "lumigraph/core/vec.h"
#include "viewer/frame_history.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lumigraph::viewer {

struct PanelReadout {
    std::string method, basis;
    int threads = 0;
    FrameRates rates;
    int frame_width = 0, frame_height = 0; ///< the frame on screen
    int divisor = 1;                       ///< its reduction (1 = full size)
    std::uint64_t frame_id = 0;            ///< the shown frame's request id (new frame: new id)
    /// The shown frame's own counters (gl: "used", "bound", "new", "old", "uploaded" megatexels), as --stats names
    /// them.
    std::vector<std::pair<std::string, double>> counters;
    Vec3 eye, look_at;
    bool overlay = false;
    double focal_plane_z = 0, aperture = 0; ///< the view's lens
    std::string depth = "plane";            ///< the shown frame's depth: "plane" or "stored" (the depth maps)
    double st_z = 1;                        ///< slab 0's depth: the focal plane slider's scale
    bool recording = false;
    double last_input_to_photon_ms = 0; ///< 0 until an input was answered on screen
    std::string gl_version;
    std::string message; ///< the last screenshot, path or error line
};

nlohmann::json readout_json(const PanelReadout& readout);

} // namespace lumigraph::viewer
