// SPDX-License-Identifier: MIT
// The UV tiles a frame draws (paper 4.2.1), computed without GL: shared by the `gl` renderer and `lumigraph analyze`.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/slab.h"

#include <array>
#include <cstddef>
#include <vector>

namespace lumigraph {

/// One axis of a node image cut into tiles. A tile owns the bilinear footprints whose lower sample index j0 (clamped
/// as rt clamps it, j0 in [0, n-2]) lies in [begin, begin + size); it stores one more sample (the border) so linear
/// filtering across its upper edge reads the same texels as the whole image would.
struct TileGrid {
    int samples = 1; ///< samples along the axis
    int size = 1;    ///< samples each tile owns (the last one owns the rest)
    int count = 1;   ///< tiles along the axis

    int begin(int t) const { return t * size; }
    /// End of the samples tile t owns (the statistics count these).
    int own_end(int t) const { return t == count - 1 ? samples : (t + 1) * size; }
    /// End of the samples tile t stores: its own plus the one-sample border, within the image.
    int stored_end(int t) const { return own_end(t) + 1 < samples ? own_end(t) + 1 : samples; }
    /// The tile owning the footprint with lower sample j0.
    int tile_of(int j0) const { return j0 / size < count ? j0 / size : count - 1; }
};

/// `tiles` (>= 1) tiles along an axis of `samples` samples; fewer if the axis is too short.
TileGrid make_tile_grid(int samples, int tiles);

/// Tiles of every node image of every slab, with one global id per (slab, node, tile).
class TileLayout {
  public:
    TileLayout(const std::vector<SlabGeometry>& slabs, int tiles);
    const TileGrid& u_grid(int slab) const { return m_u[slab]; }
    const TileGrid& v_grid(int slab) const { return m_v[slab]; }
    std::size_t tile_count() const { return m_count; }
    std::size_t tile_id(int slab, int i, int k, int tx, int ty) const;
    /// Largest stored tile in bytes (RGBA8, border included).
    std::size_t largest_tile_bytes() const { return m_largest_bytes; }

  private:
    std::vector<TileGrid> m_u, m_v;
    std::vector<int> m_ns;
    std::vector<std::size_t> m_offset;
    std::size_t m_count = 0, m_largest_bytes = 0;
};

/// The part of one node's basis support that one tile serves, as a convex polygon on the ST plane in continuous node
/// indices (sigma, tau) of its slab. Drawing the polygons of all pieces covers every pixel of the frame that has a
/// non-zero weight (each slightly enlarged; the fragment test then decides exactly).
struct TilePiece {
    int slab = 0, i = 0, k = 0;   ///< slab and ST node
    int tx = 0, ty = 0;           ///< UV tile
    std::size_t tile = 0;         ///< TileLayout::tile_id
    std::int64_t own_texels = 0;  ///< texels the tile owns (statistics)
    int stored_x0 = 0, stored_y0 = 0, stored_w = 0, stored_h = 0; ///< stored texel rectangle in the node image
    int vertex_count = 0;
    std::array<std::array<double, 2>, 8> polygon{}; ///< (sigma, tau), counter-clockwise
};

/// Which pipe draws node (i, k) of each slab: Hilbert rank modulo `pipes` ([slab][k * ns + i]).
std::vector<std::vector<int>> hilbert_pipe_assignment(const std::vector<SlabGeometry>& slabs, int pipes);

/// The pieces `camera` (world space) needs this frame for nodes that `pipe` owns under `assignment` (pipe < 0: all):
/// nodes whose support meets the visible part of the ST plane, and of each only the tiles that support maps onto.
/// Ordered by slab, node row, node, tile row, tile.
std::vector<TilePiece> visible_tile_pieces(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                           const Camera& camera, Basis basis,
                                           const std::vector<std::vector<int>>& assignment, int pipe);

} // namespace lumigraph
