// SPDX-License-Identifier: MIT
// Camera and camera-path JSON: {"eye","look_at","up","fov_deg","width","height"} or the film-plane form
// {"eye","film_origin","film_x","film_y","width","height"}; a path is a JSON list of cameras.
#pragma once

#include "lumigraph/core/camera.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace lumigraph {

/// Parses one camera; errors name `source` (a file name) and the field.
Camera camera_from_json(const nlohmann::json& j, const std::string& source);
/// The film-plane form, which round-trips every camera exactly.
nlohmann::json camera_to_json(const Camera& camera);

Camera read_camera_file(const std::string& path);
/// A path file holds a non-empty JSON list of cameras.
std::vector<Camera> read_camera_path_file(const std::string& path);
void write_camera_path_file(const std::string& path, const std::vector<Camera>& cameras);

} // namespace lumigraph
