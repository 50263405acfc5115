// SPDX-License-Identifier: MIT
// Camera grids: node assignment checks, regular-grid fitting and parallel decoding into a slab.
#include "lumigraph/io/import/camera_grid.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/import/focus_distance_estimate.h"
#include "lumigraph/parallel/guided_for.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

namespace lumigraph {

GridFit fit_regular_grid(const std::vector<double>& coordinate, const std::vector<int>& index) {
    const double n = double(coordinate.size());
    double si = 0, sc = 0, sii = 0, sic = 0;
    for (std::size_t v = 0; v < coordinate.size(); ++v) {
        si += index[v];
        sc += coordinate[v];
        sii += double(index[v]) * index[v];
        sic += double(index[v]) * coordinate[v];
    }
    const double det = n * sii - si * si;
    GridFit f;
    f.b = det > 0 ? (n * sic - si * sc) / det : 0;
    f.a = (sc - f.b * si) / n;
    return f;
}

void measure_grid_deviation(CameraGrid& grid) {
    const double step_s = grid.st.width() / (grid.ns - 1), step_t = grid.st.height() / (grid.nt - 1);
    double sum2 = 0;
    grid.max_deviation_s = grid.max_deviation_t = 0;
    for (const GridView& v : grid.views) {
        const double ds = (v.s_measured - (grid.st.x0 + v.i * step_s)) / step_s;
        const double dt = (v.t_measured - (grid.st.y0 + v.k * step_t)) / step_t;
        grid.max_deviation_s = std::max(grid.max_deviation_s, std::abs(ds));
        grid.max_deviation_t = std::max(grid.max_deviation_t, std::abs(dt));
        sum2 += ds * ds + dt * dt;
    }
    grid.rms_deviation = grid.views.empty() ? 0 : std::sqrt(sum2 / double(grid.views.size()));
}

bool has_image_extension(const std::string& name) {
    std::string ext = std::filesystem::path(name).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

namespace {

// Copies a decoded image into its node image (same row order: row 0 is v0).
void copy_node_image(const Image& image, Rgba8* node) {
    const std::size_t n = std::size_t(image.width()) * image.height();
    std::memcpy(node, image.data(), n * sizeof(Rgba8));
}

std::string size_mismatch(const std::string& path, const Image& image, int nu, int nv, const std::string& reference) {
    return fmt::format("{}: image is {}x{} but {} is {}x{}: every view must have the same size", path, image.width(),
                       image.height(), reference, nu, nv);
}

// The focus distance of parallel-axis views from the neighbouring pairs of the centre row and the centre column
// (decoded here, in parallel; decoded again by the load, which keeps one image per node in memory at a time).
double estimate_grid_focus_distance(const CameraGrid& grid, const std::vector<int>& view_of_node, int width, int height,
                                    const std::string& reference, WorkerPool& pool) {
    const int centre_i = grid.ns / 2, centre_k = grid.nt / 2;
    std::vector<int> nodes; // k * ns + i of every view used
    for (int i = 0; i < grid.ns; ++i) nodes.push_back(centre_k * grid.ns + i);
    for (int k = 0; k < grid.nt; ++k)
        if (k != centre_k) nodes.push_back(k * grid.ns + centre_i);
    std::vector<Image> images(nodes.size());
    std::vector<std::optional<std::string>> errors(nodes.size());
    guided_for(pool, nodes.size(), [&](std::size_t n, int) {
        if (interrupt_requested()) return false;
        const GridView& view = grid.views[std::size_t(view_of_node[std::size_t(nodes[n])])];
        try {
            images[n] = read_image(view.path);
            if (images[n].width() != width || images[n].height() != height)
                throw Error(size_mismatch(view.path, images[n], width, height, reference));
        } catch (const std::exception& e) {
            errors[n] = e.what();
        }
        return true;
    });
    throw_if_interrupted("import stopped while estimating the focus distance; nothing written");
    // The lowest-numbered bad view, as the load reports it.
    std::optional<std::size_t> bad;
    for (std::size_t n = 0; n < nodes.size(); ++n)
        if (errors[n] && (!bad || view_of_node[std::size_t(nodes[n])] < view_of_node[std::size_t(nodes[*bad])]))
            bad = n;
    if (bad) throw Error(*errors[*bad]);
    const auto image_of = [&](int i, int k) {
        return &images[std::size_t(std::find(nodes.begin(), nodes.end(), k * grid.ns + i) - nodes.begin())];
    };
    const double step_s = grid.st.width() / (grid.ns - 1), step_t = grid.st.height() / (grid.nt - 1);
    std::vector<NeighbourViews> pairs;
    for (int i = 0; i + 1 < grid.ns; ++i)
        pairs.push_back({image_of(i, centre_k), image_of(i + 1, centre_k), false, step_s});
    for (int k = 0; k + 1 < grid.nt; ++k)
        pairs.push_back({image_of(centre_i, k), image_of(centre_i, k + 1), true, step_t});
    return estimate_focus_distance(pairs, grid.parallel_axes->tan_half_fov, pool, grid.parallel_axes->description);
}

} // namespace

LightField load_camera_grid(const CameraGrid& grid, WorkerPool& pool, const std::function<void(double)>& progress) {
    if (grid.views.empty()) fail("{}: no views to import", grid.source);
    if (grid.ns < 2 || grid.nt < 2)
        fail("{}: a {}x{} camera grid has too few cameras: a light field needs at least 2x2", grid.source, grid.ns,
             grid.nt);
    // Exactly one view per node
    std::vector<int> view_of_node(std::size_t(grid.ns) * grid.nt, -1);
    for (std::size_t v = 0; v < grid.views.size(); ++v) {
        const GridView& view = grid.views[v];
        LUMIGRAPH_CHECK(view.i >= 0 && view.i < grid.ns && view.k >= 0 && view.k < grid.nt);
        int& slot = view_of_node[std::size_t(view.k) * grid.ns + view.i];
        if (slot >= 0) fail("{}: same camera as {}", view.path, grid.views[std::size_t(slot)].path);
        slot = int(v);
    }
    for (std::size_t n = 0; n < view_of_node.size(); ++n)
        if (view_of_node[n] < 0)
            fail("{}: no view of camera ({}, {}) of the {}x{} grid", grid.source, int(n % std::size_t(grid.ns)),
                 int(n / std::size_t(grid.ns)), grid.ns, grid.nt);

    // The first view fixes the size (unless the source declared it)
    const Image first = read_image(grid.views[0].path);
    int nu = first.width(), nv = first.height();
    const std::string reference = grid.required_nu > 0 ? grid.source + " (declared)" : grid.views[0].path;
    if (grid.required_nu > 0 && (nu != grid.required_nu || nv != grid.required_nv))
        throw Error(size_mismatch(grid.views[0].path, first, grid.required_nu, grid.required_nv, reference));
    if (nu > max_uv_samples_per_axis || nv > max_uv_samples_per_axis)
        fail("{}: image is {}x{}, larger than {} per side", grid.views[0].path, nu, nv, max_uv_samples_per_axis);

    SlabGeometry g;
    if (grid.parallel_axes) {
        ParallelAxisCameras cameras = *grid.parallel_axes;
        if (cameras.focus_distance == 0) {
            cameras.focus_distance = estimate_grid_focus_distance(grid, view_of_node, nu, nv, reference, pool);
            cameras.focus_estimated = true;
        }
        g = parallel_axis_slab(grid.st, grid.ns, grid.nt, nu, nv, cameras);
    } else {
        g.ns = grid.ns;
        g.nt = grid.nt;
        g.nu = nu;
        g.nv = nv;
        g.st = grid.st;
        g.st_z = grid.st_z;
        g.uv = grid.uv_extent(nu, nv);
    }
    g.validate(grid.source);
    Slab slab = Slab::allocate(g);
    // A decoded view into its node image: as it is, or shifted onto the reference plane
    const auto place = [&](const Image& image, const GridView& view) {
        Rgba8* node = slab.mutable_node_image(view.i, view.k);
        if (grid.parallel_axes)
            shift_view(image, view_offset(g, nu, nv, view.i, view.k), g.nu, g.nv, node);
        else
            copy_node_image(image, node);
    };
    place(first, grid.views[0]);

    // Decode the rest in parallel; errors are kept per view so the lowest-numbered bad view is reported
    const std::size_t count = grid.views.size();
    std::vector<std::optional<std::string>> errors(count);
    std::atomic<bool> failed{false};
    const GuidedForResult run = guided_for(
        pool, count - 1,
        [&](std::size_t q, int) {
            // Stop at the next view on an interrupt or once any view failed.
            if (interrupt_requested() || failed.load(std::memory_order_relaxed)) return false;
            const GridView& view = grid.views[q + 1];
            try {
                const Image image = read_image(view.path);
                if (image.width() != nu || image.height() != nv)
                    throw Error(size_mismatch(view.path, image, nu, nv, reference));
                place(image, view);
            } catch (const std::exception& e) {
                errors[q + 1] = e.what();
                failed = true;
            }
            return true;
        },
        [&](std::size_t finished) {
            if (progress) progress(double(1 + finished) / double(count));
        });
    // An interrupt wins over a view that failed meanwhile: the user asked to stop.
    throw_if_interrupted(fmt::format("import stopped after {} of {} views; nothing written", 1 + run.finished, count));
    for (const auto& e : errors)
        if (e) throw Error(*e);
    if (progress) progress(1.0);
    std::vector<Slab> slabs;
    slabs.push_back(std::move(slab));
    return LightField(std::move(slabs));
}

} // namespace lumigraph
