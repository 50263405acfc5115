// SPDX-License-Identifier: MIT
// Renderers (and their worker pools) kept per light field between Python calls, so that a render costs a frame, not
// a renderer's set-up; one renderer serves one call at a time, so concurrent calls get one each.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lumigraph::python {

/// A renderer of one configuration, its pool, and the image it renders into.
struct CachedRenderer {
    std::string key;
    std::unique_ptr<WorkerPool> pool;
    std::unique_ptr<Renderer> renderer;
    Image image;
};

class RendererCache {
  public:
    explicit RendererCache(std::shared_ptr<const LightField> light_field) : m_light_field(std::move(light_field)) {}

    /// An idle renderer of `method` with `options` on `threads` (>= 1) workers, or a new one. Throws lumigraph::Error
    /// for an unknown method or option (make_renderer's message). Call without the GIL: making one may take long.
    std::unique_ptr<CachedRenderer> acquire(const std::string& method, const RenderOptions& options, int threads);
    /// Puts a renderer back after a call that completed (one that threw is dropped: it may hold pending frames).
    void release(std::unique_ptr<CachedRenderer> renderer);

    /// Most idle renderers kept; the oldest goes first.
    static constexpr std::size_t max_idle = 8;

  private:
    std::shared_ptr<const LightField> m_light_field;
    std::mutex m_mutex;
    std::vector<std::unique_ptr<CachedRenderer>> m_idle;
};

} // namespace lumigraph::python
