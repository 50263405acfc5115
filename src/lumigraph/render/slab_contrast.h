// SPDX-License-Identifier: MIT
// What sw's resolution rule knows of a slab's samples (render/cpu/sw_frame.h measures it; docs/architecture.md, "sw").
#pragma once

namespace lumigraph {

/// Two statistics of a slab's node images, in levels (RMS over RGB channels and a regular subset of the samples).
struct SlabContrast {
    /// How much neighbouring node images differ: the intermediate's error between texels grows with this times the
    /// ST step per texel (detail::node_contrast).
    double nodes = 0;
    /// How curved a node image is along u and v (second differences): where the lookups fall between a node's
    /// samples (a focal plane off the UV plane, depth correction), the warp's error between texels grows with this
    /// times the samples per texel (detail::uv_curvature_of_squares).
    double uv_curvature = 0;
};

} // namespace lumigraph
