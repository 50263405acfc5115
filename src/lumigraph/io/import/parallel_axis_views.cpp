// SPDX-License-Identifier: MIT
// Parallel-axis views onto a common reference plane: the shared slab and one bilinear translation per view.
#include "lumigraph/io/import/parallel_axis_views.h"

#include "lumigraph/core/error.h"

#include <algorithm>
#include <cmath>

namespace lumigraph {

SlabGeometry parallel_axis_slab(const Rect& st, int ns, int nt, int width, int height,
                                const ParallelAxisCameras& cameras) {
    const double d = cameras.focus_distance;
    const double pitch = 2 * d * cameras.tan_half_fov / width;
    // The grid's span in pixels at D; the slack absorbs decimal rounding of spans that are whole pixels.
    const double span_x = st.width() / pitch, span_y = st.height() / pitch;
    const double common_x = std::floor(width - span_x + 1e-9), common_y = std::floor(height - span_y + 1e-9);
    if (!(common_x >= 1 && common_y >= 1))
        fail("{}: focus_distance = {:.6g}{}: no part of the reference plane there is seen by every view (the grid "
             "spans {:.1f} x {:.1f} pixels of the {}x{} images)",
             cameras.description, d, cameras.focus_estimated ? " (estimated)" : "", span_x, span_y, width, height);
    SlabGeometry g;
    g.ns = ns;
    g.nt = nt;
    g.nu = int(common_x);
    g.nv = int(common_y);
    g.st = st;
    g.st_z = d;
    const double cu = 0.5 * (st.x0 + st.x1), cv = 0.5 * (st.y0 + st.y1);
    g.uv = {cu - 0.5 * g.nu * pitch, cu + 0.5 * g.nu * pitch, cv - 0.5 * g.nv * pitch, cv + 0.5 * g.nv * pitch};
    return g;
}

PixelOffset view_offset(const SlabGeometry& slab, int width, int height, int i, int k) {
    const double pitch = slab.uv.width() / slab.nu;
    const Vec3 node = slab.node_position(i, k);
    const double cu = 0.5 * (slab.uv.x0 + slab.uv.x1), cv = 0.5 * (slab.uv.y0 + slab.uv.y1);
    return {0.5 * (width - slab.nu) - (node.x - cu) / pitch, 0.5 * (height - slab.nv) - (node.y - cv) / pitch};
}

void shift_view(const Image& view, PixelOffset offset, int nu, int nv, Rgba8* node) {
    const int w = view.width(), h = view.height();
    // Offsets within rounding of a whole pixel are that pixel (the slab's edge samples sit on the images' edges)
    const auto snapped = [](double o) { return std::abs(o - std::round(o)) < 1e-6 ? std::round(o) : o; };
    offset = {snapped(offset.x), snapped(offset.y)};
    const double fx0 = std::floor(offset.x), fy0 = std::floor(offset.y);
    // One pair of weights per axis: the same fraction for every sample of the view
    const float fx = float(offset.x - fx0), fy = float(offset.y - fy0);
    const int x0 = int(fx0), y0 = int(fy0);
    LUMIGRAPH_CHECK(x0 >= 0 && y0 >= 0 && x0 + nu - 1 <= w - 1 && y0 + nv - 1 <= h - 1);
    const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
    for (int l = 0; l < nv; ++l) {
        const Rgba8* r0 = view.row(y0 + l);
        const Rgba8* r1 = view.row(std::min(y0 + l + 1, h - 1));
        Rgba8* out = node + std::size_t(l) * nu;
        for (int j = 0; j < nu; ++j) {
            const int xa = x0 + j, xb = std::min(xa + 1, w - 1);
            const auto mix = [&](std::uint8_t Rgba8::*c) {
                const float v =
                    w00 * float(r0[xa].*c) + w10 * float(r0[xb].*c) + w01 * float(r1[xa].*c) + w11 * float(r1[xb].*c);
                return std::uint8_t(std::min(255.0f, v + 0.5f));
            };
            out[j] = {mix(&Rgba8::r), mix(&Rgba8::g), mix(&Rgba8::b), mix(&Rgba8::a)};
        }
    }
}

} // namespace lumigraph
