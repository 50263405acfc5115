// SPDX-License-Identifier: MIT
// A container opened for rendering: its compressed slabs decoded whole at load, or band by band as frames need
// them (DecodedTileCache) where the method can (rt, sw).
#pragma once

#include "lumigraph/render/decoded/decoded_tile_cache.h"
#include "lumigraph/render/renderer.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace lumigraph {

enum class DecodeMode { whole, tiles };

/// "whole" or "tiles" (the CLI's --decode); throws lumigraph::Error naming the value otherwise.
DecodeMode decode_mode_of(std::string_view name);

class RenderableLightField {
  public:
    /// Opens `path` (read_stored_light_field). A container with compressed slabs is decoded whole on `threads`
    /// workers when `mode` is whole or `method` cannot decode tiles; otherwise it gets a cache of `budget_bytes`.
    /// `memory_limit` (bytes; 0: none) bounds what the light field holds: raw samples, compressed payloads and the
    /// cache's bands. Through the cache the budget is cut to what the payloads leave of it; samples stored raw or
    /// decoded whole above it are refused. Throws lumigraph::Error naming `path` and the bytes either way.
    RenderableLightField(const std::string& path, std::string_view method, DecodeMode mode, std::size_t budget_bytes,
                         int threads = 0, std::uint64_t memory_limit = 0);

    /// The light field as the renderers read it (behind a cache only the resident bands hold samples).
    const LightField& light_field() const { return m_cache ? m_cache->light_field() : m_whole; }
    /// The cache, or nullptr where everything is decoded (or raw).
    DecodedTileCache* cache() const { return m_cache.get(); }
    /// A renderer of `method` (renderer_registry.h), over the cache where there is one.
    std::unique_ptr<Renderer> make_renderer(std::string_view method, const RenderOptions& options,
                                            WorkerPool& pool) const;

  private:
    LightField m_whole;
    std::unique_ptr<DecodedTileCache> m_cache;
};

} // namespace lumigraph
