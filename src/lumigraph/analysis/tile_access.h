// SPDX-License-Identifier: MIT
// The gl method's texel traffic along a camera path, without GL (paper tables 4 and 5): the same tile pieces,
// caches and Hilbert shares the renderer uses.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/slab.h"
#include "lumigraph/render/tiled/gl_options.h"
#include "lumigraph/render/tiled/texel_stats.h"

#include <cstddef>
#include <vector>

namespace lumigraph {

/// Tile statistics of a camera path without GL, exactly as the `gl` renderer counts them: `pipes` caches, each with
/// its Hilbert share of the nodes and its own budget. One entry per camera (megatexels, summed over pipes).
std::vector<TexelStats> analyze_tile_access(const std::vector<SlabGeometry>& slabs, const std::vector<Camera>& cameras,
                                            Basis basis, const GlOptions& options);

/// Means over frames [first, end) of the texel statistics.
TexelStats mean_texel_stats(const std::vector<TexelStats>& frames, std::size_t first = 0);

} // namespace lumigraph
