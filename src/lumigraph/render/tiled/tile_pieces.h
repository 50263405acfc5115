// SPDX-License-Identifier: MIT
// The tile pieces a frame draws (paper 4.2.1): each visible node's basis support cut by the UV tiles it maps onto,
// computed without GL (the gl renderer draws them; `lumigraph analyze` counts them).
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/slab.h"
#include "lumigraph/render/tiled/tile_layout.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumigraph {

/// The part of one node's basis support that one tile serves, as a convex polygon of the rays' lines: on the ST plane
/// in continuous node indices (sigma, tau) of its slab where the eye lies beyond that plane, else (the eye on it or
/// between the planes, where the ST points of the rays lie at or behind the eye) on the UV plane in continuous sample
/// indices (mu, nu) of the rays' own UV points. Drawing the polygons of all pieces covers every pixel of the frame that
/// has a non-zero weight (each slightly enlarged; the fragment test then decides exactly).
struct TilePiece {
    int slab = 0, i = 0, k = 0;                                   ///< slab and ST node
    int tx = 0, ty = 0;                                           ///< UV tile
    std::size_t tile = 0;                                         ///< TileLayout::tile_id
    std::int64_t own_texels = 0;                                  ///< texels the tile owns (statistics)
    int stored_x0 = 0, stored_y0 = 0, stored_w = 0, stored_h = 0; ///< stored texel rectangle in the node image
    bool on_uv = false; ///< the polygon lies on the UV plane, in (mu, nu); else on the ST plane, in (sigma, tau)
    int vertex_count = 0;
    std::array<std::array<double, 2>, 8> polygon{}; ///< counter-clockwise in its plane's indices
};

/// The pieces `camera` (world space) needs this frame for nodes that `pipe` owns under `assignment` (pipe < 0: all):
/// nodes whose support meets the rays of the visible part of the slab, and of each only the tiles that support maps
/// onto.
/// Ordered by slab, node row, node, tile row, tile.
std::vector<TilePiece> visible_tile_pieces(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                           const Camera& camera, Basis basis,
                                           const std::vector<std::vector<int>>& assignment, int pipe);

} // namespace lumigraph
