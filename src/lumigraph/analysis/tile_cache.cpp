// SPDX-License-Identifier: MIT
// The texture cache's bookkeeping and the GL-free access-pattern study.
#include "lumigraph/analysis/tile_cache.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lumigraph {

namespace {
constexpr double texels_per_megatexel = 1024.0 * 1024.0;
/// The valid word of a tile never drawn: not the previous frame of any frame.
constexpr std::int64_t never = -1000;
}

void validate_gl_options(const GlOptions& o) {
    if (o.pipes < 1 || o.pipes > 64) fail("--pipes {} is outside 1..64", o.pipes);
    if (o.tiles < 1 || o.tiles > 256) fail("--tiles {} is outside 1..256", o.tiles);
    if (!(o.cache_mb >= 1 && o.cache_mb <= 65536)) fail("--cache-mb {} is outside 1..65536", o.cache_mb);
    if (o.max_texture_objects < 1 || o.max_texture_objects > 65536)
        fail("--max-textures {} is outside 1..65536", o.max_texture_objects);
}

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
    std::stable_sort(by_recency.begin(), by_recency.end(), [&](int a, int b) { return m_slot_used[a] > m_slot_used[b]; });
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
    for (int s = 0; s < slot_count(); ++s) (m_slot_tile[s] < 0 || m_valid[m_slot_tile[s]] != f ? idle : busy).push_back(s);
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
    return steps;
}

std::vector<TexelStats> analyze_tile_access(const std::vector<SlabGeometry>& slabs, const std::vector<Camera>& cameras,
                                            Basis basis, const GlOptions& options) {
    validate_gl_options(options);
    const TileLayout layout(slabs, options.tiles);
    const auto assignment = hilbert_pipe_assignment(slabs, options.pipes);
    std::vector<TileCache> caches;
    for (int p = 0; p < options.pipes; ++p)
        caches.emplace_back(layout.tile_count(), options.cache_mb * 1024 * 1024, options.max_texture_objects,
                            layout.largest_tile_bytes());
    std::vector<TexelStats> out;
    for (const Camera& camera : cameras) {
        TexelStats s;
        for (int p = 0; p < options.pipes; ++p)
            caches[p].plan_frame(visible_tile_pieces(slabs, layout, camera, basis, assignment, p), s);
        out.push_back(s);
    }
    return out;
}

nlohmann::json frame_stats_json(const std::vector<FrameStats>& frames) {
    nlohmann::json list = nlohmann::json::array();
    for (const FrameStats& f : frames)
        list.push_back({{"used", f.texels.used},
                        {"bound", f.texels.bound},
                        {"new", f.texels.added},
                        {"old", f.texels.dropped},
                        {"uploaded", f.texels.uploaded},
                        {"ms", f.milliseconds}});
    return {{"frames", list}};
}

void write_frame_stats_file(const std::string& path, const std::vector<FrameStats>& frames) {
    write_text_atomically(path, frame_stats_json(frames).dump(1) + "\n");
}

TexelStats mean_texel_stats(const std::vector<TexelStats>& frames, std::size_t first) {
    TexelStats m;
    if (frames.size() <= first) return m;
    for (std::size_t n = first; n < frames.size(); ++n) m += frames[n];
    const double k = 1.0 / double(frames.size() - first);
    m.used *= k, m.bound *= k, m.added *= k, m.dropped *= k, m.uploaded *= k;
    return m;
}

} // namespace lumigraph
