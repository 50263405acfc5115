// SPDX-License-Identifier: MIT
#include "viewer/frame_worker.h"

#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer_registry.h"

#include <exception>
#include <memory>

namespace lumigraph::viewer {

FrameWorker::FrameWorker(const LightField& light_field, int threads,
                         std::map<std::string, MethodOptions> options_by_method, int depth_vote,
                         std::function<void()> wake)
    : m_light_field(light_field), m_threads(threads), m_options(std::move(options_by_method)), m_depth_vote(depth_vote),
      m_wake(std::move(wake)), m_thread([this] { run(); }) {}

FrameWorker::~FrameWorker() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wanted.notify_all();
    m_thread.join();
}

std::uint64_t FrameWorker::request(FrameRequest request) {
    std::uint64_t id;
    {
        std::lock_guard lock(m_mutex);
        id = request.id = m_next_id++;
        m_waiting = std::move(request);
    }
    m_wanted.notify_all();
    return id;
}

std::optional<FinishedFrame> FrameWorker::take_newest() {
    std::lock_guard lock(m_mutex);
    std::optional<FinishedFrame> f = std::move(m_finished);
    m_finished.reset();
    return f;
}

std::optional<std::string> FrameWorker::take_error() {
    std::lock_guard lock(m_mutex);
    std::optional<std::string> e = std::move(m_error);
    m_error.reset();
    return e;
}

bool FrameWorker::busy() const {
    std::lock_guard lock(m_mutex);
    return m_rendering || m_waiting.has_value();
}

std::uint64_t FrameWorker::rendered() const {
    std::lock_guard lock(m_mutex);
    return m_rendered;
}

std::uint64_t FrameWorker::dropped() const {
    std::lock_guard lock(m_mutex);
    return m_dropped;
}

void FrameWorker::run() {
    // The pool lives on this thread: it takes part in every frame as worker 0, so the window thread never does.
    WorkerPool pool(m_threads);
    std::unique_ptr<Renderer> renderer;
    std::string renderer_method;
    Basis renderer_basis = Basis::bilinear;
    DepthSource renderer_depth = DepthSource::plane;
    for (;;) {
        FrameRequest r;
        {
            std::unique_lock lock(m_mutex);
            m_wanted.wait(lock, [&] { return m_stop || m_waiting.has_value(); });
            if (m_stop) return;
            r = std::move(*m_waiting);
            m_waiting.reset();
            m_rendering = true;
        }
        std::optional<std::string> error;
        FinishedFrame f;
        try {
            if (!renderer || renderer_method != r.method || renderer_basis != r.basis || renderer_depth != r.depth) {
                RenderOptions options;
                options.basis = r.basis;
                options.depth = r.depth;
                options.depth_vote_radius = m_depth_vote;
                if (auto it = m_options.find(r.method); it != m_options.end()) options.method = it->second;
                auto made = make_renderer(r.method, m_light_field, options, pool);
                renderer = std::move(made);
                renderer_method = r.method;
                renderer_basis = r.basis;
                renderer_depth = r.depth;
            }
            renderer->submit(r.camera);
            renderer->collect(f.image, f.stats);
            f.request = std::move(r);
            f.finished_at = Clock::now();
        } catch (const std::exception& e) {
            error = e.what();
        }
        {
            std::lock_guard lock(m_mutex);
            m_rendering = false;
            if (error) {
                m_error = std::move(error);
            } else {
                ++m_rendered;
                if (m_finished) ++m_dropped;
                m_finished = std::move(f);
            }
        }
        if (m_wake) m_wake();
    }
}

} // namespace lumigraph::viewer
