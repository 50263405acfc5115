// SPDX-License-Identifier: MIT
#include "lumigraph/render/decoded/renderable_light_field.h"

#include "lumigraph/core/error.h"
#include "lumigraph/render/decoded/tile_decoding_renderer.h"
#include "lumigraph/render/renderer_registry.h"

#include <algorithm>

namespace lumigraph {

DecodeMode decode_mode_of(std::string_view name) {
    if (name == "whole") return DecodeMode::whole;
    if (name == "tiles") return DecodeMode::tiles;
    fail("--decode '{}' is not one of: tiles, whole", name);
}

RenderableLightField::RenderableLightField(const std::string& path, std::string_view method, DecodeMode mode,
                                           std::size_t budget_bytes, int threads, std::uint64_t memory_limit) {
    StoredLightField stored = read_stored_light_field(path);
    const bool cached = stored.any_compressed() && mode == DecodeMode::tiles && method_decodes_tiles(method);
    if (memory_limit > 0) {
        // Samples decoded whole (or raw), against what the cache holds besides its bands: raw slabs and payloads.
        std::uint64_t samples = 0, beside_bands = 0;
        bool any_raw = false;
        for (std::size_t s = 0; s < stored.raw.size(); ++s) {
            const auto& c = stored.compressed[s];
            any_raw = any_raw || !c;
            const std::uint64_t bytes = c ? c->geometry.sample_bytes() : stored.raw[s].geometry().sample_bytes();
            samples += bytes;
            beside_bands += c ? c->payload_bytes() : bytes;
        }
        if (!cached && samples > memory_limit)
            fail("{}: the light field's samples need {} bytes, more than the memory limit of {} bytes; {}", path,
                 samples, memory_limit,
                 stored.any_compressed()
                     ? "rt and sw render a compressed light field within it band by band (--decode tiles)"
                     : "render it across ranks (mpirun -np N lumigraph render ... --distributed --memory-limit)");
        if (cached && beside_bands >= memory_limit)
            fail("{}: the compressed payload{} need{} {} bytes, which leaves nothing of the memory limit of {} bytes "
                 "for decoded bands",
                 path, any_raw ? "s and raw slabs" : "", any_raw ? "" : "s", beside_bands, memory_limit);
        if (cached) budget_bytes = std::size_t(std::min<std::uint64_t>(budget_bytes, memory_limit - beside_bands));
    }
    if (cached)
        m_cache = std::make_unique<DecodedTileCache>(std::move(stored), budget_bytes, path);
    else
        m_whole = decode_stored_light_field(std::move(stored), path, threads);
}

std::unique_ptr<Renderer> RenderableLightField::make_renderer(std::string_view method, const RenderOptions& options,
                                                              WorkerPool& pool) const {
    if (m_cache && method_decodes_tiles(method))
        return std::make_unique<TileDecodingRenderer>(method, *m_cache, options, pool);
    if (m_cache)
        fail("method '{}' cannot render from a decoded-tile cache (rt and sw can); use --decode whole", method);
    return lumigraph::make_renderer(method, m_whole, options, pool);
}

} // namespace lumigraph
