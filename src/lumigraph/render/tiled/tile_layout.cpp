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

TileLayout::TileLayout(const std::vector<SlabGeometry>& slabs, int tiles) {
    for (const SlabGeometry& g : slabs) {
        m_u.push_back(make_tile_grid(g.nu, tiles));
        m_v.push_back(make_tile_grid(g.nv, tiles));
        m_ns.push_back(g.ns);
        m_offset.push_back(m_count);
        m_count += std::size_t(g.ns) * g.nt * m_u.back().count * m_v.back().count;
        const std::size_t w = std::size_t(m_u.back().stored_end(0) - m_u.back().begin(0));
        const std::size_t h = std::size_t(m_v.back().stored_end(0) - m_v.back().begin(0));
        m_largest_bytes = std::max(m_largest_bytes, w * h * 4);
    }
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

} // namespace lumigraph
