// SPDX-License-Identifier: MIT
#include "lumigraph/render/decoded/renderable_light_field.h"

#include "lumigraph/core/error.h"
#include "lumigraph/render/decoded/tile_decoding_renderer.h"
#include "lumigraph/render/renderer_registry.h"

namespace lumigraph {

DecodeMode decode_mode_of(std::string_view name) {
    if (name == "whole") return DecodeMode::whole;
    if (name == "tiles") return DecodeMode::tiles;
    fail("--decode '{}' is not one of: tiles, whole", name);
}

RenderableLightField::RenderableLightField(const std::string& path, std::string_view method, DecodeMode mode,
                                           std::size_t budget_bytes, int threads) {
    StoredLightField stored = read_stored_light_field(path);
    if (stored.any_compressed() && mode == DecodeMode::tiles && method_decodes_tiles(method))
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
