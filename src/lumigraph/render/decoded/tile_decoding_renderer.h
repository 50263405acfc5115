// SPDX-License-Identifier: MIT
// rt or sw over a decoded-tile cache: before each frame, the bands it reads are made resident (decoded where missing),
// then the method renders the cache's light field as it would a raw one.
#pragma once

#include "lumigraph/render/decoded/decoded_tile_cache.h"
#include "lumigraph/render/renderer.h"

#include <memory>
#include <string_view>

namespace lumigraph {

/// Counters: the method's own, plus "decoded_tiles" (bands decoded for the frame), "needed_tiles" (bands it reads),
/// "evicted_tiles", "decode_ms" (included in the frame's milliseconds), "resident_mib" (decoded MiB resident after
/// it) and "over_budget" (1 if the frame alone needs more than the budget).
class TileDecodingRenderer final : public Renderer {
  public:
    /// `method` is "rt" or "sw" (throws lumigraph::Error otherwise); `cache` and `pool` must outlive the renderer.
    TileDecodingRenderer(std::string_view method, DecodedTileCache& cache, const RenderOptions& options,
                         WorkerPool& pool);

    const char* method() const override { return m_inner->method(); }
    FrameStats render(const Camera& camera, Image& out) override;
    const Image* layer(std::string_view name) const override { return m_inner->layer(name); }

  private:
    DecodedTileCache& m_cache;
    RenderOptions m_options;
    WorkerPool& m_pool;
    bool m_sw = false;
    double m_sw_scale = 1;
    bool m_depth = false; ///< --depth stored
    std::vector<SlabContrast> m_contrasts;
    std::vector<SlabGeometry> m_geometries;
    std::unique_ptr<Renderer> m_inner;
};

/// Whether `method` can render over a decoded-tile cache (rt, sw).
bool method_decodes_tiles(std::string_view method);

} // namespace lumigraph
