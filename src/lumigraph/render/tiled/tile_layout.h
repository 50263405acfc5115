// SPDX-License-Identifier: MIT
// UV tiles of node images (paper 4.2.1): how every node image of every slab is cut into tiles, without GL.
#pragma once

#include "lumigraph/lightfield/slab.h"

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

/// Where a tile id of a TileLayout lies: its slab, ST node (i, k) and tile (tx, ty) within the node image.
struct TileAddress {
    int slab = 0, i = 0, k = 0, tx = 0, ty = 0;
};

/// Tiles of every node image of every slab, with one global id per (slab, node, tile).
class TileLayout {
  public:
    /// The most tiles a layout may hold: gl draws one textured quad per visible tile and keeps per-tile state in
    /// every pipe's cache, so a 4096x4096-node slab of 1x1 samples cost 124 s and 6.1 GiB for one 16x16 frame.
    static constexpr std::size_t max_tiles = std::size_t(1) << 20;

    /// Throws lumigraph::Error, naming the counts, if the slabs' nodes times tiles exceed max_tiles.
    TileLayout(const std::vector<SlabGeometry>& slabs, int tiles);
    /// Each node image of slab n cut into bands of whole rows, rows_per_band[n] footprints each (one tile along u):
    /// the units of the CPU methods' decoded-tile cache, contiguous in memory. Not bound by max_tiles (no quads).
    static TileLayout row_bands(const std::vector<SlabGeometry>& slabs, const std::vector<int>& rows_per_band);
    const TileGrid& u_grid(int slab) const { return m_u[slab]; }
    const TileGrid& v_grid(int slab) const { return m_v[slab]; }
    std::size_t tile_count() const { return m_count; }
    std::size_t tile_id(int slab, int i, int k, int tx, int ty) const;
    /// The inverse of tile_id; `id` < tile_count().
    TileAddress locate(std::size_t id) const;
    /// One past the last tile id of `slab` (the ids of a slab are contiguous).
    std::size_t slab_end(int slab) const { return slab + 1 < int(m_offset.size()) ? m_offset[slab + 1] : m_count; }
    /// Largest stored tile in bytes (RGBA8, border included).
    std::size_t largest_tile_bytes() const { return m_largest_bytes; }

  private:
    TileLayout() = default;
    void add_slab(const SlabGeometry& g, const TileGrid& u, const TileGrid& v);

    std::vector<TileGrid> m_u, m_v;
    std::vector<int> m_ns;
    std::vector<std::size_t> m_offset;
    std::size_t m_count = 0, m_largest_bytes = 0;
};

} // namespace lumigraph
