// SPDX-License-Identifier: MIT
#include "viewer/path_recorder.h"

#include "viewer/timestamped_name.h"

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
    if (!m_cameras.empty()) {
        const Camera& l = m_cameras.back();
        if (l.eye == c.eye && l.film_origin == c.film_origin && l.film_x == c.film_x && l.film_y == c.film_y &&
            l.width == c.width && l.height == c.height)
            return;
    }
    m_cameras.push_back(c);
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
