// SPDX-License-Identifier: MIT
// Camera sequences on the command line: one camera (-o FILE.png) or a path (--path P.json -o DIR/frame_NNNN.png).
#pragma once

#include "camera_options.h"

#include "lumigraph/core/camera.h"

#include <string>
#include <vector>

namespace lumigraph::cli {

struct FrameSequence {
    std::vector<Camera> cameras;
    std::vector<std::string> outputs; ///< one PNG path per camera
};

/// The cameras of `--path` (outputs DIR/frame_NNNN.png, DIR created) or of the camera options (output as given).
FrameSequence resolve_frame_sequence(const CameraOptions& camera, const std::string& path_file,
                                     const std::string& output);

} // namespace lumigraph::cli
