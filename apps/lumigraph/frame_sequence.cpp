// SPDX-License-Identifier: MIT
// Camera sequences on the command line.
#include "frame_sequence.h"

#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"

#include <fmt/format.h>

#include <filesystem>

namespace lumigraph::cli {

FrameSequence resolve_frame_sequence(const CameraOptions& camera, const std::string& path_file,
                                     const std::string& output) {
    FrameSequence seq;
    if (path_file.empty()) {
        seq.cameras.push_back(camera.resolve());
        seq.outputs.push_back(output);
        return seq;
    }
    if (camera.given()) fail("give either --path or a camera, not both");
    seq.cameras = read_camera_path_file(path_file);
    std::error_code ec;
    std::filesystem::create_directories(output, ec);
    if (ec || !std::filesystem::is_directory(output))
        fail("{}: cannot create the output folder for --path: {}", output, ec ? ec.message() : "not a folder");
    for (std::size_t i = 0; i < seq.cameras.size(); ++i)
        seq.outputs.push_back((std::filesystem::path(output) / fmt::format("frame_{:04}.png", i)).string());
    return seq;
}

} // namespace lumigraph::cli
