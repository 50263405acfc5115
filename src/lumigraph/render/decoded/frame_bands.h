// SPDX-License-Identifier: MIT
// Which row bands of which node images a frame of rt or sw reads (render/tiled/tile_layout.h, TileLayout::row_bands):
// rt's are gl's tile pieces (render/tiled/tile_pieces.h) over the same visible ST region, sw's follow its intermediate
// grid texel row by texel row.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/tiled/tile_layout.h"

#include <cstddef>
#include <vector>

namespace lumigraph {

/// Bands (ids of `layout`, made by TileLayout::row_bands for `slabs`) holding every sample rt's kernels weight for
/// `camera` (world space): the pieces gl draws (for any eye: tile_pieces.h), each tile with its border row.
std::vector<std::size_t> rt_frame_bands(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                        const Camera& camera, Basis basis);

/// Bands holding every sample sw's reconstruction of `frame`'s intermediates weights (margins and the constant
/// basis's pieces included): per slab, the node columns its texel columns reach times, per texel row, the node rows
/// and UV rows that row reaches.
std::vector<std::size_t> sw_frame_bands(const detail::SwFrame& frame, const std::vector<SlabGeometry>& slabs,
                                        const TileLayout& layout, Basis basis);

/// Every band of each node image that some band of `bands` belongs to: what the depth-corrected lookups of the same
/// frame read (depth_corrected_reconstruction.h). They weight the plain lookups' nodes, but each looks up where the
/// line from the node through the ray's point at its depth meets the UV plane, anywhere in the node's image; the
/// vote and the fixed points read only depth maps, which a compressed slab keeps raw.
std::vector<std::size_t> whole_node_bands(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                          const std::vector<std::size_t>& bands);

} // namespace lumigraph
