// SPDX-License-Identifier: MIT
#include "lumigraph/render/decoded/tile_decoding_renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/sw_renderer.h"
#include "lumigraph/render/decoded/frame_bands.h"
#include "lumigraph/render/renderer_registry.h"

#include <chrono>

namespace lumigraph {

bool method_decodes_tiles(std::string_view method) {
    return method == "rt" || method == "sw";
}

TileDecodingRenderer::TileDecodingRenderer(std::string_view method, DecodedTileCache& cache,
                                           const RenderOptions& options, WorkerPool& pool)
    : m_cache(cache), m_options(options), m_pool(pool), m_sw(method == "sw") {
    if (!method_decodes_tiles(method))
        fail("method '{}' cannot render from a decoded-tile cache (rt and sw can)", method);
    check_render_options(options);
    m_depth = options.depth == DepthSource::stored; // (whole images of the plain lookups' nodes: whole_node_bands)
    for (const Slab& s : cache.light_field().slabs()) m_geometries.push_back(s.geometry());
    if (m_sw) {
        const MethodSpec& spec = renderer_method("sw");
        m_sw_scale = resolve_method_options("sw", spec.options, options.method).get("sw-scale");
        for (int s = 0; s < cache.light_field().slab_count(); ++s) m_contrasts.push_back(cache.contrast(s));
        m_inner = std::make_unique<SwRenderer>(cache.light_field(), options, pool, m_contrasts);
    } else {
        m_inner = std::make_unique<RtRenderer>(cache.light_field(), options, pool);
    }
}

FrameStats TileDecodingRenderer::render(const Camera& camera, Image& out) {
    const auto start = std::chrono::steady_clock::now();
    camera.validate(m_sw ? "sw camera" : "rt camera");
    std::vector<std::size_t> bands =
        m_sw ? sw_frame_bands(detail::make_sw_frame(m_cache.light_field(), camera, m_options.basis, 0, m_sw_scale,
                                                    m_contrasts, m_depth),
                              m_geometries, m_cache.layout(), m_options.basis)
             : rt_frame_bands(m_geometries, m_cache.layout(), camera, m_options.basis);
    if (m_depth) bands = whole_node_bands(m_geometries, m_cache.layout(), bands);
    const FrameDecode d = m_cache.make_resident(bands, m_pool);
    FrameStats stats = m_inner->render(camera, out);
    stats.counters.add("needed_tiles", double(d.needed));
    stats.counters.add("decoded_tiles", double(d.decoded));
    stats.counters.add("evicted_tiles", double(d.evicted));
    stats.counters.add("decode_ms", d.decode_ms);
    stats.counters.add("resident_mib", double(d.resident_bytes) / (1 << 20));
    stats.counters.add("over_budget", d.over_budget ? 1 : 0);
    stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

} // namespace lumigraph
