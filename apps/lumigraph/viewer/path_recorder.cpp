// SPDX-License-Identifier: MIT
#include "viewer/path_recorder.h"

#include "viewer/timestamped_name.h"
#include "viewer/view_camera.h"

#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"

#include <fmt/core.h>

namespace lumigraph::viewer {

void PathRecorder::start() {
    m_cameras.clear();
    m_recording = true;
}

void PathRecorder::add(const Camera& c) {
    if (!m_recording) return;
    if (m_cameras.empty() || !same_camera(m_cameras.back(), c)) m_cameras.push_back(c);
}

std::string PathRecorder::stop() {
    m_recording = false;
    if (m_cameras.empty()) return "recording stopped: the view did not move, no path written";
    try {
        const std::string name = timestamped_name(m_folder, "path", "json");
        write_camera_path_file(name, m_cameras);
        return fmt::format("path of {} cameras written to {} (lumigraph render FILE --path {} -o DIR/)",
                           m_cameras.size(), name, name);
    } catch (const Error& e) {
        return e.what();
    }
}

} // namespace lumigraph::viewer
