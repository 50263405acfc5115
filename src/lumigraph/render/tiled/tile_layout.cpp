// SPDX-License-Identifier: MIT
// UV tiles of node images.
#include "lumigraph/render/tiled/tile_layout.h"

#include "lumigraph/core/error.h"

#include <algorithm>

namespace lumigraph {

TileGrid make_tile_grid(int samples, int tiles) {
    TileGrid g;
    g.samples = samples;
    if (samples <= 2) return g;                 // one footprint position (or none): one tile
    g.size = (samples - 1 + tiles - 1) / tiles; // footprints j0 = 0 .. samples-2 split into `tiles` runs
    g.count = (samples - 2) / g.size + 1;
    return g;
}

void TileLayout::add_slab(const SlabGeometry& g, const TileGrid& u, const TileGrid& v) {
    m_u.push_back(u);
    m_v.push_back(v);
    m_ns.push_back(g.ns);
    m_offset.push_back(m_count);
    m_count += std::size_t(g.ns) * g.nt * u.count * v.count;
    const std::size_t w = std::size_t(u.stored_end(0) - u.begin(0));
    const std::size_t h = std::size_t(v.stored_end(0) - v.begin(0));
    m_largest_bytes = std::max(m_largest_bytes, w * h * 4);
}

TileLayout TileLayout::row_bands(const std::vector<SlabGeometry>& slabs, const std::vector<int>& rows_per_band) {
    TileLayout layout;
    for (std::size_t n = 0; n < slabs.size(); ++n) {
        const SlabGeometry& g = slabs[n];
        TileGrid v;
        v.samples = g.nv;
        if (g.nv > 2) {
            v.size = std::max(1, rows_per_band[n]);
            v.count = (g.nv - 2) / v.size + 1;
        }
        layout.add_slab(g, make_tile_grid(g.nu, 1), v);
    }
    return layout;
}

TileLayout::TileLayout(const std::vector<SlabGeometry>& slabs, int tiles) {
    for (const SlabGeometry& g : slabs) add_slab(g, make_tile_grid(g.nu, tiles), make_tile_grid(g.nv, tiles));
    if (m_count > max_tiles) {
        std::size_t nodes = 0;
        for (const SlabGeometry& g : slabs) nodes += std::size_t(g.ns) * g.nt;
        fail("gl: {} ST nodes in {} slab(s) cut into {} UV tile(s) per side make {} tiles, more than the {} one frame "
             "can draw (one textured quad each); render this light field with --method rt or sw, or use fewer --tiles",
             nodes, slabs.size(), tiles, m_count, max_tiles);
    }
}

std::size_t TileLayout::tile_id(int slab, int i, int k, int tx, int ty) const {
    const TileGrid &u = m_u[slab], &v = m_v[slab];
    return m_offset[slab] + ((std::size_t(k) * m_ns[slab] + i) * v.count + ty) * u.count + tx;
}

TileAddress TileLayout::locate(std::size_t id) const {
    TileAddress a;
    a.slab = int(std::upper_bound(m_offset.begin(), m_offset.end(), id) - m_offset.begin()) - 1;
    const TileGrid &u = m_u[a.slab], &v = m_v[a.slab];
    std::size_t local = id - m_offset[a.slab];
    a.tx = int(local % std::size_t(u.count));
    local /= std::size_t(u.count);
    a.ty = int(local % std::size_t(v.count));
    local /= std::size_t(v.count);
    a.i = int(local % std::size_t(m_ns[a.slab]));
    a.k = int(local / std::size_t(m_ns[a.slab]));
    return a;
}

} // namespace lumigraph
