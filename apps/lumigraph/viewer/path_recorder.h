// SPDX-License-Identifier: MIT
// `P`: records the full-size camera of every view the user moves to, and writes them as a camera path JSON that
// `lumigraph render --path` and `bench` replay (FOLDER/path-<time>.json, written atomically).
#pragma once

#include "lumigraph/core/camera.h"

#include <string>
#include <vector>

namespace lumigraph::viewer {

class PathRecorder {
  public:
    explicit PathRecorder(std::string folder) : m_folder(std::move(folder)) {}
    bool recording() const { return m_recording; }
    void start();
    /// Adds `camera` unless it equals the last one added.
    void add(const Camera& camera);
    /// Stops and writes the path; returns the line saying where (or why nothing was written).
    std::string stop();

  private:
    std::string m_folder;
    bool m_recording = false;
    std::vector<Camera> m_cameras;
};

} // namespace lumigraph::viewer
