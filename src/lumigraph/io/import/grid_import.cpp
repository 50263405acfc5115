// SPDX-License-Identifier: MIT
// grid.json -> camera grid.
#include "lumigraph/io/import/grid_import.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/json_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace lumigraph {
namespace {

double positive(const nlohmann::json& j, const std::string& path, const char* key) {
    if (!j.contains(key)) fail("{}: {}: missing", path, key);
    const auto& v = j.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() > 0))
        fail("{}: {} = {}: expected a positive number", path, key, json_excerpt(v));
    return v.get<double>();
}

int count(const nlohmann::json& j, const std::string& path, const char* key) {
    if (!j.contains(key)) fail("{}: {}: missing", path, key);
    const auto& v = j.at(key);
    if (!v.is_number_integer() || v.get<long long>() < 2 || v.get<long long>() > max_st_nodes_per_axis)
        fail("{}: {} = {}: expected a whole number in 2..{}", path, key, json_excerpt(v), max_st_nodes_per_axis);
    return v.get<int>();
}

std::string text(const nlohmann::json& j, const std::string& path, const char* key, const char* fallback) {
    if (!j.contains(key)) return fallback;
    if (!j.at(key).is_string()) fail("{}: {} = {}: expected a string", path, key, json_excerpt(j.at(key)));
    return j.at(key).get<std::string>();
}

} // namespace

CameraGrid scan_grid(const std::string& folder) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(folder)) fail("{}: not a folder", folder);
    const std::string path = (fs::path(folder) / grid_description_name).string();
    nlohmann::json j = read_json_file(path);
    if (!j.is_object()) fail("{}: expected a JSON object", path);
    const int cols = count(j, path, "columns"), rows = count(j, path, "rows");
    if (!j.contains("spacing") || !j["spacing"].is_array() || j["spacing"].size() != 2 ||
        !j["spacing"][0].is_number() || !j["spacing"][1].is_number() || !(j["spacing"][0].get<double>() > 0) ||
        !(j["spacing"][1].get<double>() > 0))
        fail("{}: spacing: expected [step along columns, step along rows], both positive", path);
    const double step_s = j["spacing"][0].get<double>(), step_t = j["spacing"][1].get<double>();
    if (j.contains("rectified") && !j["rectified"].is_boolean())
        fail("{}: rectified = {}: expected true or false", path, json_excerpt(j["rectified"]));
    const bool rectified = j.value("rectified", true);
    // Rectified views share the plane at focal_plane_distance; unrectified ones are shifted onto the plane at
    // focus_distance, which then is the reference plane (one distance, never two that could disagree).
    if (rectified && j.contains("focus_distance"))
        fail("{}: focus_distance: only used with \"rectified\": false (rectified views lie on the plane at "
             "focal_plane_distance)",
             path);
    if (!rectified && j.contains("focal_plane_distance"))
        fail("{}: focal_plane_distance: not used with \"rectified\": false (the views are shifted onto the plane at "
             "focus_distance, estimated where absent)",
             path);
    const double distance = rectified                      ? positive(j, path, "focal_plane_distance")
                            : j.contains("focus_distance") ? positive(j, path, "focus_distance")
                                                           : 0;
    const double fov = positive(j, path, "fov_deg");
    if (fov >= 180) fail("{}: fov_deg = {}: expected less than 180", path, fov);
    const std::string order = text(j, path, "order", "row_major"), first = text(j, path, "first", "top_left");
    if (order != "row_major" && order != "column_major")
        fail("{}: order = \"{}\": expected \"row_major\" or \"column_major\"", path, order);
    if (first != "top_left" && first != "bottom_left" && first != "top_right" && first != "bottom_right")
        fail("{}: first = \"{}\": expected top_left, bottom_left, top_right or bottom_right", path, first);

    // The image files, in the given order
    std::vector<std::string> files;
    if (j.contains("images")) {
        if (!j["images"].is_array()) fail("{}: images: expected a list of file names", path);
        for (const auto& name : j["images"]) {
            if (!name.is_string()) fail("{}: images: {} is not a file name", path, json_excerpt(name));
            files.push_back((fs::path(folder) / name.get<std::string>()).string());
        }
    } else {
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.is_regular_file() && has_image_extension(entry.path().filename().string()))
                files.push_back(entry.path().string());
        std::sort(files.begin(), files.end());
    }
    const std::size_t expected = std::size_t(cols) * rows;
    if (files.size() != expected)
        fail("{}: {} images for a {}x{} grid (expected {}){}", path, files.size(), cols, rows, expected,
             files.size() < expected ? ": missing views" : "");
    for (const std::string& f : files)
        if (!fs::is_regular_file(f)) fail("{}: missing view (listed in {})", f, path);

    CameraGrid grid;
    grid.format = "grid";
    grid.source = folder;
    grid.ns = cols;
    grid.nt = rows;
    const double half_s = 0.5 * step_s * (cols - 1), half_t = 0.5 * step_t * (rows - 1);
    grid.st = {-half_s, half_s, -half_t, half_t};
    const double tan_half_fov = std::tan(fov * 3.14159265358979323846 / 360);
    if (rectified) {
        grid.st_z = distance;
        const double width = 2 * distance * tan_half_fov;
        grid.uv_extent = [width](int nu, int nv) {
            const double h = width * nv / nu;
            return Rect{-width / 2, width / 2, -h / 2, h / 2};
        };
    } else {
        grid.parallel_axes = ParallelAxisCameras{tan_half_fov, distance, false, path};
    }
    const bool from_right = first.ends_with("right"), from_top = first.starts_with("top");
    for (std::size_t n = 0; n < files.size(); ++n) {
        const int a = int(n % std::size_t(order == "row_major" ? cols : rows));
        const int b = int(n / std::size_t(order == "row_major" ? cols : rows));
        const int col = order == "row_major" ? a : b, row = order == "row_major" ? b : a;
        GridView v;
        v.path = files[n];
        v.i = from_right ? cols - 1 - col : col;
        v.k = from_top ? rows - 1 - row : row;
        v.s_measured = grid.st.x0 + v.i * step_s;
        v.t_measured = grid.st.y0 + v.k * step_t;
        grid.views.push_back(v);
    }
    return grid;
}

} // namespace lumigraph
