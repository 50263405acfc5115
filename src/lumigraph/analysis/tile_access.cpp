// SPDX-License-Identifier: MIT
// The GL-free access-pattern study.
#include "lumigraph/analysis/tile_access.h"

#include "lumigraph/parallel/node_assignment.h"
#include "lumigraph/render/tiled/tile_cache.h"

namespace lumigraph {

std::vector<TexelStats> analyze_tile_access(const std::vector<SlabGeometry>& slabs, const std::vector<Camera>& cameras,
                                            Basis basis, const GlOptions& options) {
    options.validate();
    const TileLayout layout(slabs, options.tiles);
    const auto assignment = hilbert_node_assignment(slabs, options.pipes);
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

TexelStats mean_texel_stats(const std::vector<TexelStats>& frames, std::size_t first) {
    TexelStats m;
    if (frames.size() <= first) return m;
    for (std::size_t n = first; n < frames.size(); ++n) m += frames[n];
    const double k = 1.0 / double(frames.size() - first);
    m.used *= k, m.bound *= k, m.added *= k, m.dropped *= k, m.uploaded *= k, m.uploaded_mib *= k;
    return m;
}

} // namespace lumigraph
