// SPDX-License-Identifier: MIT
// The texture cache of the tiled GPU method (paper 4.2.1) as bookkeeping without GL: which texture object each tile
// uses, in which order tiles are drawn, and the per-frame statistics of tables 4 and 5.
#pragma once

#include "lumigraph/render/tiled/texel_stats.h"
#include "lumigraph/render/tiled/tile_pieces.h"

#include <cstdint>
#include <vector>

namespace lumigraph {

/// One draw of a frame in cache order: piece `piece` (index into the frame's pieces) from texture object `slot`,
/// which must first be loaded with the piece's tile if `upload`.
struct CacheStep {
    std::size_t piece = 0;
    int slot = 0;
    bool upload = false;
};

/// Texture objects ("slots") bound to tiles. Each tile keeps the last frame it was drawn in (the paper's valid word)
/// and its slot (-1: not bound); each slot keeps the tile it holds (the back-reference). Core OpenGL has no residency
/// query, so the cache models residency: of the bound slots, the most recently drawn ones that fit the budget are
/// resident. There are enough slots for twice the budget, at most `max_slots` (the paper's rule).
class TileCache {
  public:
    TileCache(std::size_t tile_count, double budget_bytes, int max_slots, std::size_t largest_tile_bytes);

    int slot_count() const { return int(m_slot_tile.size()); }
    /// Plans one frame: every piece once, in the paper's order (bound resident tiles, bound non-resident ones, then
    /// the rest, on the slots of tiles not drawn this frame first and the others after), and adds the frame's
    /// statistics (megatexels) to `stats`.
    std::vector<CacheStep> plan_frame(const std::vector<TilePiece>& pieces, TexelStats& stats);

  private:
    std::vector<std::int64_t> m_valid;     ///< per tile: last frame drawn (a large negative number if never)
    std::vector<int> m_tile_slot;          ///< per tile: slot, -1 if not bound
    std::vector<std::int64_t> m_slot_tile; ///< per slot: tile it holds, -1 if none
    std::vector<std::int64_t> m_slot_used; ///< per slot: last frame it was drawn from
    std::vector<std::size_t> m_slot_bytes; ///< per slot: bytes of the tile it holds
    std::vector<std::size_t> m_last_tiles; ///< tiles drawn in the previous frame
    std::vector<std::int64_t> m_last_texels;
    double m_budget_bytes = 0;
    std::int64_t m_frame = 0;
};

} // namespace lumigraph
