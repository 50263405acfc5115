// SPDX-License-Identifier: MIT
// A camera grid on disk (one image file per ST node; rectified, or parallel-axis views shifted onto a common plane)
// and its parallel loading into a one-slab light field.
#pragma once

#include "lumigraph/io/import/parallel_axis_views.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lumigraph {

/// One camera of a grid: its image file, the ST node it fills and where the camera really was (slab-space ST
/// coordinates; equal to the node position for rigs on an exact grid).
struct GridView {
    std::string path;
    int i = 0, k = 0;                      ///< ST node indices (i along s, k along t; 0 = minimum)
    double s_measured = 0, t_measured = 0; ///< measured camera position on the ST plane (slab space)
};

/// Everything an importer learned from a source before decoding images. Each image must be the view of the UV
/// rectangle from its camera (a node image, DESIGN.md 1), the UV rectangle may depend on the image size; or, with
/// `parallel_axes`, the view of a parallel-axis camera, which the load shifts onto the common reference plane.
struct CameraGrid {
    std::string format;                   ///< "stanford", "hci" or "grid"
    std::string source;                   ///< the folder, for messages
    int ns = 0, nt = 0;                   ///< nodes along s and t
    Rect st;                              ///< ST extent (slab space)
    double st_z = 1;                      ///< distance camera plane -> reference plane
    int required_nu = 0, required_nv = 0; ///< image size the source declares (0 = take the first image's)
    /// UV extent (slab space) for images of nu x nv pixels.
    std::function<Rect(int nu, int nv)> uv_extent;
    /// Set for unrectified parallel-axis views: then st_z and uv_extent are unused, the slab is parallel_axis_slab's
    /// at the focus distance (estimated from the views where it is 0).
    std::optional<ParallelAxisCameras> parallel_axes;
    std::vector<GridView> views; ///< exactly one per node, any order
    /// Largest distance of a measured position from its node, in grid steps along s and t (0 for exact grids).
    double max_deviation_s = 0, max_deviation_t = 0;
    /// Root-mean-square of those distances, in grid steps.
    double rms_deviation = 0;
};

/// A regular grid a + b * index fitted by least squares to measured coordinates (b > 0 for increasing coordinates).
struct GridFit {
    double a = 0, b = 0;
};
GridFit fit_regular_grid(const std::vector<double>& coordinate, const std::vector<int>& index);

/// Fills `grid.max_deviation_*` and `rms_deviation` from the views' measured positions and the node positions.
void measure_grid_deviation(CameraGrid& grid);

/// Decodes every view's image in parallel on `pool` (guided queue over views) straight into its node image; row 0 of
/// each image (the bottom, as read_image returns it) is v0. Parallel-axis views are shifted onto the reference plane
/// as they are decoded (shift_view); without a focus distance, the centre row's and centre column's views are
/// decoded first to estimate it (estimate_focus_distance) from their neighbouring pairs. Checks that every node has
/// exactly one view and that every image has the same size (and the declared one, if any). Throws lumigraph::Error
/// naming the offending file. `progress(fraction)` is called from the calling thread only.
LightField load_camera_grid(const CameraGrid& grid, WorkerPool& pool,
                            const std::function<void(double fraction)>& progress = {});

/// Whether a file name ends in .png, .jpg or .jpeg (any case).
bool has_image_extension(const std::string& name);

} // namespace lumigraph
