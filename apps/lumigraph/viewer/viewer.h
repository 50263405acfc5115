// SPDX-License-Identifier: MIT
// `lumigraph view`'s window loop: input to camera, camera to the render thread, newest frame to the screen, the
// panel over it; interactive, or replaying a camera path and writing each displayed frame.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/method_options.h"
#include "lumigraph/render/renderer.h"

#include <map>
#include <string>
#include <vector>

namespace lumigraph::viewer {

struct ViewerSettings {
    std::string method = "rt";
    Basis basis = Basis::bilinear;
    int threads = 1;
    int width = 512, height = 512; ///< the window's initial size, and the full-size frame's until it is resized
    double fov_deg = 36;
    double focal_plane_z = 0, aperture = 0; ///< the initial lens (camera.h); R resets to it
    /// The initial depth (render --depth); Z toggles it where the file has depth maps. With the depth maps the view
    /// has no lens (they set each ray's focus).
    DepthSource depth = DepthSource::plane;
    int depth_vote = auto_depth_vote_radius;                ///< with the depth maps (RenderOptions::depth_vote_radius)
    std::map<std::string, MethodOptions> options_by_method; ///< every method's own options
    std::vector<std::string> methods;                       ///< what M cycles through, in order
    std::string output_folder = ".";                        ///< where S and P write
    /// Replay: show these cameras in order, one finished frame each, write each to `replay_outputs` (if given) and
    /// quit.
    std::vector<Camera> replay;
    std::vector<std::string> replay_outputs;
    std::string stats_file;  ///< written at exit: the frames shown, as `render --stats`, plus the panel readout
    std::string window_shot; ///< replay: the window as drawn at the last frame (panel included) to this PNG
    bool panel = true;
    bool overlay = false;
    bool reduce_while_moving = true; ///< MotionResolution's rule; off: every frame full size
};

/// Opens the window and runs until Esc (or the window closes, or the replay ends). Throws lumigraph::Error.
void run_viewer(const LightField& light_field, const ViewerSettings& settings);

} // namespace lumigraph::viewer
