// SPDX-License-Identifier: MIT
// Camera and camera-path JSON parsing with errors that name the file and the field.
#include "lumigraph/core/camera_json.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/json_file.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace lumigraph {
namespace {

using nlohmann::json;

Vec3 vec3_field(const json& j, const char* key, const std::string& source) {
    if (!j.contains(key)) fail("{}: camera field '{}' is missing", source, key);
    const json& v = j.at(key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
        fail("{}: camera field '{}' must be a list of 3 numbers", source, key);
    const Vec3 r{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
    if (!is_finite(r)) fail("{}: camera field '{}' is not finite", source, key);
    return r;
}

int size_field(const json& j, const char* key, const std::string& source) {
    if (!j.contains(key)) fail("{}: camera field '{}' is missing", source, key);
    const json& v = j.at(key);
    if (!v.is_number_integer()) fail("{}: camera field '{}' must be an integer", source, key);
    const auto n = v.get<long long>();
    if (n < 1 || n > max_image_side)
        fail("{}: camera field '{}' = {} is outside 1..{}", source, key, n, max_image_side);
    return int(n);
}

double number_field(const json& j, const char* key, double absent, const std::string& source) {
    if (!j.contains(key)) return absent;
    if (!j.at(key).is_number()) fail("{}: camera field '{}' must be a number", source, key);
    const double v = j.at(key).get<double>();
    if (!std::isfinite(v)) fail("{}: camera field '{}' is not finite", source, key);
    return v;
}

/// The lens fields (camera.h), both optional; checked by Camera::validate.
Camera with_lens(Camera c, const json& j, const std::string& source) {
    c.focal_plane_z = number_field(j, "focal_plane_z", 0.0, source);
    c.aperture = number_field(j, "aperture", 0.0, source);
    c.validate(source.c_str());
    return c;
}

Camera pinhole_from_json(const json& j, const std::string& source);

} // namespace

Camera camera_from_json(const json& j, const std::string& source) {
    if (!j.is_object()) fail("{}: a camera must be a JSON object", source);
    return with_lens(pinhole_from_json(j, source), j, source);
}

namespace {

Camera pinhole_from_json(const json& j, const std::string& source) {
    const int width = size_field(j, "width", source);
    const int height = size_field(j, "height", source);
    if (j.contains("film_origin")) {
        Camera c;
        c.eye = vec3_field(j, "eye", source);
        c.film_origin = vec3_field(j, "film_origin", source);
        c.film_x = vec3_field(j, "film_x", source);
        c.film_y = vec3_field(j, "film_y", source);
        c.width = width;
        c.height = height;
        c.validate(source.c_str());
        return c;
    }
    if (!j.contains("fov_deg")) fail("{}: camera field 'fov_deg' is missing (or give 'film_origin')", source);
    if (!j.at("fov_deg").is_number()) fail("{}: camera field 'fov_deg' must be a number", source);
    const double fov = j.at("fov_deg").get<double>();
    if (!(fov >= min_fov_deg && fov < 180))
        fail("{}: camera field 'fov_deg' = {} is outside [{}, 180)", source, fov, min_fov_deg);
    const Vec3 up = j.contains("up") ? vec3_field(j, "up", source) : Vec3{0, 1, 0};
    try {
        return Camera::look_at(vec3_field(j, "eye", source), vec3_field(j, "look_at", source), up, fov, width, height);
    } catch (const Error& e) {
        fail("{}: {}", source, e.what());
    }
}

} // namespace

json camera_to_json(const Camera& c) {
    auto v = [](const Vec3& p) { return json::array({p.x, p.y, p.z}); };
    json j{{"eye", v(c.eye)},       {"film_origin", v(c.film_origin)},
           {"film_x", v(c.film_x)}, {"film_y", v(c.film_y)},
           {"width", c.width},      {"height", c.height}};
    // The lens only where it is not the plain two-plane lookup, so paths without one read as before.
    if (c.focal_plane_z != 0) j["focal_plane_z"] = c.focal_plane_z;
    if (c.aperture != 0) j["aperture"] = c.aperture;
    return j;
}

Camera read_camera_file(const std::string& path) {
    return camera_from_json(read_json_file(path), path);
}

std::vector<Camera> read_camera_path_file(const std::string& path) {
    const json j = read_json_file(path);
    if (!j.is_array()) fail("{}: a camera path must be a JSON list of cameras", path);
    if (j.empty()) fail("{}: the camera path is empty", path);
    std::vector<Camera> cameras;
    cameras.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i)
        cameras.push_back(camera_from_json(j[i], fmt::format("{}[{}]", path, i)));
    return cameras;
}

void write_camera_path_file(const std::string& path, const std::vector<Camera>& cameras) {
    json j = json::array();
    for (const Camera& c : cameras) j.push_back(camera_to_json(c));
    write_text_atomically(path, j.dump(1) + "\n");
}

} // namespace lumigraph
