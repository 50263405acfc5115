// SPDX-License-Identifier: MIT
// Unrectified parallel-axis camera grids: the slab their views share on a chosen reference plane, and each view
// shifted onto it by a sub-pixel translation.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/slab.h"

#include <string>

namespace lumigraph {

/// A grid of identical pinhole cameras on the camera plane (slab z = st_z), all looking down -z with parallel
/// optical axes and no lens shift: each image is centred on its own camera's axis, image +x along +s, +y along +t
/// (row 0 at the bottom, as read_image returns it), square pixels.
struct ParallelAxisCameras {
    double tan_half_fov = 0;      ///< tan(horizontal field of view / 2) of each camera's image
    double focus_distance = 0;    ///< camera plane -> common reference plane (slab units); 0 = estimate from the images
    bool focus_estimated = false; ///< set by the import once it estimated focus_distance
    std::string description;      ///< grid.json's path, for messages
};

/// The slab that views of `width` x `height` pixels from cameras at the nodes of `st` (ns x nt) share on the plane
/// at `focus_distance` D: st_z = D; sample pitch = one image pixel's footprint there, p = 2 D tan_half_fov / width;
/// UV = the samples every view sees (their centres inside every image), centred on the grid: nu = floor(width -
/// st.width() / p) by nv = floor(height - st.height() / p). Throws lumigraph::Error naming `cameras.description`
/// if no sample is seen by all views.
SlabGeometry parallel_axis_slab(const Rect& st, int ns, int nt, int width, int height,
                                const ParallelAxisCameras& cameras);

/// Where node image sample (j, l) of node (i, k) lies in that camera's own image, in pixel indices (pixel x's centre
/// at x): (j + x, l + y). The camera at (s, t) sees the reference plane point (X, Y) at pixel index
/// x = (X - s) / p + width / 2 - 0.5, so x = (width - nu) / 2 - (s - s_centre) / p (likewise y): one constant
/// translation per camera, within [0, width - 1 - (nu - 1)] by construction of parallel_axis_slab.
struct PixelOffset {
    double x = 0, y = 0;
};
PixelOffset view_offset(const SlabGeometry& slab, int width, int height, int i, int k);

/// Node image (slab.nu x slab.nv samples, row 0 at v0) from a camera image by bilinear interpolation at
/// (j + offset.x, l + offset.y) over R, G, B and A; exact copies for whole-pixel offsets. Indices past the image
/// (at most rounding beyond its last pixel centre) are clamped to it.
void shift_view(const Image& view, PixelOffset offset, int nu, int nv, Rgba8* node);

} // namespace lumigraph
