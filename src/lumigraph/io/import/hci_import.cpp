// SPDX-License-Identifier: MIT
// HCI benchmark: parameters.cfg parsing and the camera grid it describes.
#include "lumigraph/io/import/hci_import.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace lumigraph {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

using Ini = std::map<std::string, std::string>; // "section.key" -> value

Ini parse_ini(const std::string& path) {
    std::istringstream in(read_text_file(path));
    Ini ini;
    std::string line, section;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        line = trim(line);
        if (line.empty() || line[0] == '#' || line[0] == ';') continue;
        if (line.front() == '[') {
            if (line.back() != ']') fail("{}: line {}: unterminated section header '{}'", path, number, excerpt(line));
            section = trim(line.substr(1, line.size() - 2));
            continue;
        }
        const auto eq = line.find('=');
        if (eq == std::string::npos) fail("{}: line {}: expected key = value, got '{}'", path, number, excerpt(line));
        ini[section + "." + trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
    }
    return ini;
}

double positive_number(const Ini& ini, const std::string& path, const std::string& key) {
    const auto it = ini.find(key);
    const auto dot = key.find('.');
    const std::string where = fmt::format("[{}] {}", key.substr(0, dot), key.substr(dot + 1));
    if (it == ini.end()) fail("{}: {}: missing", path, where);
    double value = 0;
    const char* b = it->second.data();
    const char* e = b + it->second.size();
    const auto r = std::from_chars(b, e, value);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(value))
        fail("{}: {} = '{}': not a number", path, where, excerpt(it->second));
    if (!(value > 0)) fail("{}: {} = '{}': must be positive", path, where, excerpt(it->second));
    return value;
}

int positive_count(const Ini& ini, const std::string& path, const std::string& key, int limit) {
    const double v = positive_number(ini, path, key);
    const auto dot = key.find('.');
    if (v != std::floor(v) || v > limit)
        fail("{}: [{}] {} = '{}': expected a whole number in 1..{}", path, key.substr(0, dot), key.substr(dot + 1),
             excerpt(ini.at(key)), limit);
    return int(v);
}

double pixels_per_unit_disparity(const HciParameters& p) {
    // f in pixels times the baseline in metres
    const int larger = std::max(p.resolution_x, p.resolution_y);
    return p.focal_length_mm / p.sensor_size_mm * larger * (p.baseline_mm / 1000);
}

} // namespace

HciParameters read_hci_parameters(const std::string& path) {
    const Ini ini = parse_ini(path);
    HciParameters p;
    p.focal_length_mm = positive_number(ini, path, "intrinsics.focal_length_mm");
    p.sensor_size_mm = positive_number(ini, path, "intrinsics.sensor_size_mm");
    p.resolution_x = positive_count(ini, path, "intrinsics.image_resolution_x_px", max_uv_samples_per_axis);
    p.resolution_y = positive_count(ini, path, "intrinsics.image_resolution_y_px", max_uv_samples_per_axis);
    p.cams_x = positive_count(ini, path, "extrinsics.num_cams_x", max_st_nodes_per_axis);
    p.cams_y = positive_count(ini, path, "extrinsics.num_cams_y", max_st_nodes_per_axis);
    p.baseline_mm = positive_number(ini, path, "extrinsics.baseline_mm");
    p.focus_distance_m = positive_number(ini, path, "extrinsics.focus_distance_m");
    if (p.cams_x < 2 || p.cams_y < 2)
        fail("{}: a {}x{} camera grid: a light field needs at least 2x2 cameras", path, p.cams_x, p.cams_y);
    return p;
}

double hci_disparity_of_z(const HciParameters& p, double z) {
    // Depth from the camera plane Z = F - z; disparity = f b (1/Z - 1/F)
    const double f_distance = p.focus_distance_m;
    return pixels_per_unit_disparity(p) * (1 / (f_distance - z) - 1 / f_distance);
}

double hci_z_of_disparity(const HciParameters& p, double disparity) {
    const double f_distance = p.focus_distance_m;
    return f_distance - 1 / (disparity / pixels_per_unit_disparity(p) + 1 / f_distance);
}

CameraGrid scan_hci(const std::string& folder) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(folder)) fail("{}: not a folder", folder);
    const std::string cfg = (fs::path(folder) / "parameters.cfg").string();
    if (!fs::exists(cfg)) fail("{}: missing (the HCI benchmark's camera description)", cfg);
    const HciParameters p = read_hci_parameters(cfg);

    CameraGrid grid;
    grid.format = "hci";
    grid.source = folder;
    grid.ns = p.cams_x;
    grid.nt = p.cams_y;
    const double b = p.baseline_mm / 1000;
    const double half_s = 0.5 * b * (p.cams_x - 1), half_t = 0.5 * b * (p.cams_y - 1);
    grid.st = {-half_s, half_s, -half_t, half_t};
    grid.st_z = p.focus_distance_m;
    grid.required_nu = p.resolution_x;
    grid.required_nv = p.resolution_y;
    const double larger = p.focus_distance_m * p.sensor_size_mm / p.focal_length_mm;
    grid.uv_extent = [larger](int nu, int nv) {
        const double w = nu >= nv ? larger : larger * nu / nv, h = nu >= nv ? larger * nv / nu : larger;
        return Rect{-w / 2, w / 2, -h / 2, h / 2};
    };
    for (int row = 0; row < p.cams_y; ++row)
        for (int col = 0; col < p.cams_x; ++col) {
            GridView v;
            v.path = (fs::path(folder) / fmt::format("input_Cam{:03}.png", p.cams_x * row + col)).string();
            if (!fs::exists(v.path))
                fail("{}: missing view (row {}, column {} of the {}x{} grid in parameters.cfg)", v.path, row, col,
                     p.cams_x, p.cams_y);
            v.i = col;
            v.k = p.cams_y - 1 - row;
            v.s_measured = grid.st.x0 + v.i * b;
            v.t_measured = grid.st.y0 + v.k * b;
            grid.views.push_back(v);
        }
    return grid;
}

} // namespace lumigraph
