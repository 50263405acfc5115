// SPDX-License-Identifier: MIT
#include "renderer_cache.h"

#include "lumigraph/render/renderer_registry.h"

#include <fmt/format.h>

namespace lumigraph::python {
namespace {

std::string cache_key(const std::string& method, const RenderOptions& options, int threads) {
    std::string key =
        fmt::format("{}|{}|{}|{},{},{},{}", method, basis_name(options.basis), threads, options.background.r,
                    options.background.g, options.background.b, options.background.a);
    for (const auto& [name, value] : options.method.values()) key += fmt::format("|{}={}", name, value);
    if (options.depth == DepthSource::stored) key += fmt::format("|depth vote {}", options.depth_vote_radius);
    return key;
}

} // namespace

std::unique_ptr<CachedRenderer> RendererCache::acquire(const std::string& method, const RenderOptions& options,
                                                       int threads) {
    const std::string key = cache_key(method, options, threads);
    {
        const std::lock_guard lock(m_mutex);
        for (auto it = m_idle.begin(); it != m_idle.end(); ++it)
            if ((*it)->key == key) {
                std::unique_ptr<CachedRenderer> found = std::move(*it);
                m_idle.erase(it);
                return found;
            }
    }
    auto made = std::make_unique<CachedRenderer>();
    made->key = key;
    made->pool = std::make_unique<WorkerPool>(threads);
    made->renderer = make_renderer(method, *m_light_field, options, *made->pool);
    return made;
}

void RendererCache::release(std::unique_ptr<CachedRenderer> renderer) {
    std::unique_ptr<CachedRenderer> evicted; // destroyed outside the lock
    const std::lock_guard lock(m_mutex);
    if (m_idle.size() >= max_idle) {
        evicted = std::move(m_idle.front());
        m_idle.erase(m_idle.begin());
    }
    m_idle.push_back(std::move(renderer));
}

} // namespace lumigraph::python
