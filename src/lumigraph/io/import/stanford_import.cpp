// SPDX-License-Identifier: MIT
// Stanford archive names -> camera grid.
#include "lumigraph/io/import/stanford_import.h"

#include "lumigraph/core/camera.h"
#include "lumigraph/core/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <regex>

namespace lumigraph {

std::optional<StanfordName> parse_stanford_name(const std::string& name) {
    static const std::regex pattern(
        R"(out_(\d{1,4})_(\d{1,4})_(-?\d+(?:\.\d+)?)_(-?\d+(?:\.\d+)?)_?\.(?:png|jpg|jpeg))", std::regex::icase);
    // File names have at most 255 bytes (NAME_MAX); longer strings would only deepen libstdc++'s recursive matcher.
    if (name.size() > 255) return std::nullopt;
    std::smatch m;
    if (!std::regex_match(name, m, pattern)) return std::nullopt;
    // from_chars, not stod: a coordinate beyond double's range is "not a name", not a std::out_of_range escaping
    // (found by fuzz/stanford_name_fuzzer).
    const auto number = [&](int group, auto& value) {
        const std::string text = m[group].str();
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        return ec == std::errc() && end == text.data() + text.size();
    };
    StanfordName n;
    if (!number(1, n.row) || !number(2, n.col) || !number(3, n.y) || !number(4, n.x)) return std::nullopt;
    if (!std::isfinite(n.x) || !std::isfinite(n.y)) return std::nullopt;
    return n;
}

CameraGrid scan_stanford(const std::string& folder, const StanfordOptions& options) {
    namespace fs = std::filesystem;
    if (!(options.fov_deg >= min_fov_deg && options.fov_deg < 180))
        fail("Stanford import: field of view {} degrees is outside [{}, 180)", options.fov_deg, min_fov_deg);
    if (!std::isfinite(options.distance))
        fail("Stanford import: reference-plane distance {} is not finite (0 or less = 3x the grid width)",
             options.distance);
    if (!fs::is_directory(folder)) fail("{}: not a folder", folder);
    std::vector<std::pair<std::string, StanfordName>> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || !has_image_extension(name)) continue;
        const auto parsed = parse_stanford_name(name);
        if (!parsed)
            fail("{}: not a Stanford archive name: expected out_RR_CC_Y_X.png|jpg or out_RR_CC_Y_X_.png",
                 entry.path().string());
        files.emplace_back(entry.path().string(), *parsed);
    }
    if (files.empty()) fail("{}: no images (expected out_RR_CC_Y_X.png|jpg files)", folder);
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

    int rows = 0, cols = 0;
    for (const auto& [path, n] : files) {
        rows = std::max(rows, n.row + 1);
        cols = std::max(cols, n.col + 1);
    }
    if (rows > max_st_nodes_per_axis || cols > max_st_nodes_per_axis)
        fail("{}: a {}x{} grid is larger than {} per side", folder, cols, rows, max_st_nodes_per_axis);
    std::vector<int> seen(std::size_t(rows) * cols, -1);
    for (std::size_t f = 0; f < files.size(); ++f) {
        int& slot = seen[std::size_t(files[f].second.row) * cols + files[f].second.col];
        if (slot >= 0)
            fail("{}: row {} column {} again (also {})", files[f].first, files[f].second.row, files[f].second.col,
                 files[std::size_t(slot)].first);
        slot = int(f);
    }
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            if (seen[std::size_t(r) * cols + c] < 0)
                fail("{}: missing view out_{:02}_{:02}_*: the names span a {}x{} grid", folder, r, c, cols, rows);
    if (rows < 2 || cols < 2) fail("{}: a {}x{} grid: a light field needs at least 2x2 cameras", folder, cols, rows);

    // ST: s = X, t = -Y (see the header); nodes in the order of the fitted regular grid
    std::vector<double> s, t;
    std::vector<int> col_index, row_index;
    for (const auto& [path, n] : files) {
        s.push_back(n.x);
        t.push_back(-n.y);
        col_index.push_back(n.col);
        row_index.push_back(n.row);
    }
    GridFit fs_ = fit_regular_grid(s, col_index), ft = fit_regular_grid(t, row_index);
    const bool flip_cols = fs_.b < 0, flip_rows = ft.b < 0;
    if (fs_.b == 0 || ft.b == 0) fail("{}: camera positions do not change along the grid", folder);

    CameraGrid grid;
    grid.format = "stanford";
    grid.source = folder;
    grid.ns = cols;
    grid.nt = rows;
    for (std::size_t f = 0; f < files.size(); ++f) {
        GridView v;
        v.path = files[f].first;
        v.i = flip_cols ? cols - 1 - col_index[f] : col_index[f];
        v.k = flip_rows ? rows - 1 - row_index[f] : row_index[f];
        v.s_measured = s[f];
        v.t_measured = t[f];
        grid.views.push_back(v);
    }
    // Refit against the node indices: s_i = a + b i with b > 0
    std::vector<int> is, ks;
    for (const GridView& v : grid.views) {
        is.push_back(v.i);
        ks.push_back(v.k);
    }
    fs_ = fit_regular_grid(s, is);
    ft = fit_regular_grid(t, ks);
    grid.st = {fs_.a, fs_.a + fs_.b * (cols - 1), ft.a, ft.a + ft.b * (rows - 1)};
    measure_grid_deviation(grid);

    grid.st_z = options.distance > 0 ? options.distance : 3 * grid.st.width();
    const double cs = 0.5 * (grid.st.x0 + grid.st.x1), ct = 0.5 * (grid.st.y0 + grid.st.y1);
    const double width = 2 * grid.st_z * std::tan(options.fov_deg * 3.14159265358979323846 / 360);
    grid.uv_extent = [cs, ct, width](int nu, int nv) {
        const double height = width * nv / nu;
        return Rect{cs - width / 2, cs + width / 2, ct - height / 2, ct + height / 2};
    };
    return grid;
}

} // namespace lumigraph
