// SPDX-License-Identifier: MIT
// The texture cache's bookkeeping.
#include "lumigraph/render/tiled/tile_cache.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lumigraph {

namespace {
/// The valid word of a tile never drawn: not the previous frame of any frame.
constexpr std::int64_t never = -1000;
} // namespace

TileCache::TileCache(std::size_t tile_count, double budget_bytes, int max_slots, std::size_t largest_tile_bytes)
    : m_valid(tile_count, never), m_tile_slot(tile_count, -1), m_budget_bytes(budget_bytes) {
    const double fit = std::floor(2 * budget_bytes / double(std::max<std::size_t>(largest_tile_bytes, 1)));
    const int slots = int(std::clamp(fit, 1.0, double(max_slots)));
    m_slot_tile.assign(std::size_t(slots), -1);
    m_slot_used.assign(std::size_t(slots), -1);
    m_slot_bytes.assign(std::size_t(slots), 0);
}

std::vector<CacheStep> TileCache::plan_frame(const std::vector<TilePiece>& pieces, TexelStats& stats) {
    const std::int64_t f = m_frame++;
    std::int64_t used = 0, bound = 0, added = 0, dropped = 0, uploaded = 0;

    // Residency model: bound slots, most recently drawn first, while they fit the budget.
    std::vector<int> by_recency;
    for (int s = 0; s < slot_count(); ++s)
        if (m_slot_tile[s] >= 0) by_recency.push_back(s);
    std::stable_sort(by_recency.begin(), by_recency.end(),
                     [&](int a, int b) { return m_slot_used[a] > m_slot_used[b]; });
    std::vector<char> resident(m_slot_tile.size(), 0);
    double bytes = 0;
    for (int s : by_recency) {
        bytes += double(m_slot_bytes[s]);
        if (bytes > m_budget_bytes) break;
        resident[s] = 1;
    }

    // Mark this frame's tiles (the valid word) and sort them into the paper's groups.
    std::vector<CacheStep> steps;
    std::vector<std::size_t> bound_resident, bound_other, unbound;
    for (std::size_t n = 0; n < pieces.size(); ++n) {
        const TilePiece& p = pieces[n];
        used += p.own_texels;
        if (m_valid[p.tile] != f - 1) added += p.own_texels;
        m_valid[p.tile] = f;
        const int s = m_tile_slot[p.tile];
        if (s < 0) {
            unbound.push_back(n);
            continue;
        }
        bound += p.own_texels;
        (resident[s] ? bound_resident : bound_other).push_back(n);
    }
    for (std::size_t n = 0; n < m_last_tiles.size(); ++n)
        if (m_valid[m_last_tiles[n]] != f) dropped += m_last_texels[n];
    for (std::size_t n : bound_resident) steps.push_back({n, m_tile_slot[pieces[n].tile], false});
    for (std::size_t n : bound_other) steps.push_back({n, m_tile_slot[pieces[n].tile], false});

    // Slots for the rest: first those whose tiles are not drawn this frame (free ones, then least recently used),
    // then those already drawn from this frame, then round and round in order.
    std::vector<int> idle, busy;
    for (int s = 0; s < slot_count(); ++s)
        (m_slot_tile[s] < 0 || m_valid[m_slot_tile[s]] != f ? idle : busy).push_back(s);
    std::stable_sort(idle.begin(), idle.end(), [&](int a, int b) { return m_slot_used[a] < m_slot_used[b]; });
    std::vector<int> order = idle;
    order.insert(order.end(), busy.begin(), busy.end());
    std::size_t next = 0;
    for (std::size_t n : unbound) {
        const TilePiece& p = pieces[n];
        const int s = order[next++ % order.size()];
        if (m_slot_tile[s] >= 0) m_tile_slot[std::size_t(m_slot_tile[s])] = -1;
        m_slot_tile[s] = std::int64_t(p.tile);
        m_tile_slot[p.tile] = s;
        m_slot_bytes[s] = std::size_t(p.stored_w) * p.stored_h * 4;
        uploaded += std::int64_t(p.stored_w) * p.stored_h;
        steps.push_back({n, s, true});
    }
    for (const CacheStep& st : steps) m_slot_used[st.slot] = f;

    m_last_tiles.clear();
    m_last_texels.clear();
    for (const TilePiece& p : pieces) {
        m_last_tiles.push_back(p.tile);
        m_last_texels.push_back(p.own_texels);
    }
    stats.used += double(used) / texels_per_megatexel;
    stats.bound += double(bound) / texels_per_megatexel;
    stats.added += double(added) / texels_per_megatexel;
    stats.dropped += double(dropped) / texels_per_megatexel;
    stats.uploaded += double(uploaded) / texels_per_megatexel;
    stats.uploaded_mib += double(uploaded) * sizeof(Rgba8) / (1024.0 * 1024.0); // as decoded samples
    return steps;
}

} // namespace lumigraph
