// SPDX-License-Identifier: MIT
// Camera sequences on the command line: one camera (-o FILE.png) or a path (--path P.json -o
// DIR/frame_NNNN.png).
#pragma once

#include "camera_options.h"

#include "lumigraph/core/camera.h"

#include <exception>
#include <string>
#include <vector>

namespace lumigraph::cli {

/// Folders made for the outputs: if the command then fails (its stack unwinds with an exception), each of
/// them that is still empty is removed again, so a refused command leaves no folder behind.
class CreatedFolders {
  public:
    CreatedFolders() = default;
    CreatedFolders(CreatedFolders&& other) noexcept;
    CreatedFolders& operator=(CreatedFolders&&) = delete;
    ~CreatedFolders();
    /// create_directories(path), remembering each folder it had to make.
    void create(const std::string& path);

  private:
    std::vector<std::string> m_made; ///< deepest last
    int m_exceptions = std::uncaught_exceptions();
};

struct FrameSequence {
    std::vector<Camera> cameras;
    std::vector<std::string> outputs; ///< one PNG path per camera; empty paths where frames are not written
    CreatedFolders folders;
};

/// The cameras of `--path` (outputs DIR/frame_NNNN.png, DIR created) or of the camera options (output as
/// given); an empty `output` gives empty paths (frames that are not written). Checks every output (the frames and
/// `other_outputs`) against check_outputs before it returns: the camera files and `inputs` are never overwritten, and
/// nothing is written by a command refused here.
FrameSequence resolve_frame_sequence(const CameraOptions& camera, const std::string& path_file,
                                     const std::string& output, const std::vector<std::string>& other_outputs,
                                     std::vector<std::string> inputs);

} // namespace lumigraph::cli
