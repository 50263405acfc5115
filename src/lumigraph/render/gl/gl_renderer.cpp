// SPDX-License-Identifier: MIT
// `gl`: pipe threads driven frame by frame, partial images composited while the next frame renders.
#include "lumigraph/render/gl/gl_renderer.h"

#include "lumigraph/analysis/tile_cache.h"
#include "lumigraph/core/error.h"
#include "lumigraph/render/gl/compositor.h"
#include "lumigraph/render/gl/gl_pipe.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace lumigraph {

namespace {
std::vector<SlabGeometry> geometries_of(const LightField& lf) {
    std::vector<SlabGeometry> g;
    for (const Slab& s : lf.slabs()) g.push_back(s.geometry());
    return g;
}
} // namespace

/// One thread per pipe; the master posts a frame number and camera, each pipe renders and publishes its partial.
struct GlRenderer::Pipes {
    struct Slot {
        std::thread thread;
        detail::PartialImage partial;
        TexelStats stats;
        std::exception_ptr error;
    };
    std::vector<Slot> slots;
    std::mutex mutex;
    std::condition_variable wake, done;
    std::int64_t posted = -1; ///< frame posted to the pipes
    int finished = 0;         ///< pipes done with the posted frame
    bool ready = false, stop = false;
    int started = 0;
    std::exception_ptr start_error;
    Camera camera;

    void run(GlRenderer& r, int pipe) {
        std::unique_ptr<detail::GlPipe> gl;
        try {
            gl = std::make_unique<detail::GlPipe>(r.m_light_field, r.m_options, r.m_layout, r.m_assignment, pipe);
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!start_error) start_error = std::current_exception();
        }
        {
            std::lock_guard lock(mutex);
            ++started;
        }
        done.notify_all();
        std::int64_t seen = -1;
        for (;;) {
            Camera c;
            {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return stop || posted > seen; });
                if (stop) break;
                seen = posted;
                c = camera;
            }
            Slot& s = slots[std::size_t(pipe)];
            s.stats = {};
            try {
                if (!gl) fail("gl: pipe {} has no context", pipe);
                s.partial = gl->render(c, s.stats);
            } catch (...) {
                s.error = std::current_exception();
            }
            {
                std::lock_guard lock(mutex);
                ++finished;
            }
            done.notify_all();
        }
    }

    void post(const Camera& c) {
        {
            std::lock_guard lock(mutex);
            camera = c;
            finished = 0;
            ++posted;
        }
        wake.notify_all();
    }

    /// Stops and joins every pipe thread.
    void stop_all() {
        {
            std::lock_guard lock(mutex);
            stop = true;
        }
        wake.notify_all();
        for (auto& s : slots)
            if (s.thread.joinable()) s.thread.join();
    }

    /// Waits for the posted frame; rethrows a pipe's error.
    void wait() {
        std::unique_lock lock(mutex);
        done.wait(lock, [&] { return finished == int(slots.size()); });
        for (Slot& s : slots)
            if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
    }
};

GlRenderer::GlRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool)
    : m_light_field(light_field), m_options(options), m_pool(pool),
      m_layout(geometries_of(light_field), (validate_gl_options(options.gl), options.gl.tiles)),
      m_assignment(hilbert_pipe_assignment(geometries_of(light_field), options.gl.pipes)),
      m_pipes(std::make_unique<Pipes>()) {
    Pipes& p = *m_pipes;
    p.slots.resize(std::size_t(options.gl.pipes));
    for (int i = 0; i < options.gl.pipes; ++i) p.slots[std::size_t(i)].thread = std::thread([this, i] { m_pipes->run(*this, i); });
    std::unique_lock lock(p.mutex);
    p.done.wait(lock, [&] { return p.started == int(p.slots.size()); });
    if (p.start_error) {
        const std::exception_ptr e = p.start_error;
        lock.unlock();
        p.stop_all();
        std::rethrow_exception(e);
    }
}

GlRenderer::~GlRenderer() {
    if (m_pipes) m_pipes->stop_all();
}

void GlRenderer::render_sequence(const std::vector<Camera>& cameras,
                                 const std::function<void(std::size_t, const Image&, const FrameStats&)>& sink) {
    using clock = std::chrono::steady_clock;
    Pipes& p = *m_pipes;
    Image image;
    std::vector<clock::time_point> start(cameras.size());
    std::vector<FrameStats> stats(cameras.size());
    std::vector<detail::PartialImage> partials(p.slots.size());
    auto composite = [&](std::size_t n) {
        detail::composite_partials(partials, m_options.background, m_pool, image);
        stats[n].milliseconds = std::chrono::duration<double, std::milli>(clock::now() - start[n]).count();
        sink(n, image, stats[n]);
    };
    bool pending = false; // frame n-1 read back, not yet composited
    for (std::size_t n = 0; n < cameras.size(); ++n) {
        cameras[n].validate("gl camera");
        // A size change re-allocates the pipes' buffers: composite what they hold first.
        if (pending && (cameras[n].width != cameras[n - 1].width || cameras[n].height != cameras[n - 1].height)) {
            composite(n - 1);
            pending = false;
        }
        start[n] = clock::now();
        p.post(cameras[n]);
        if (pending) composite(n - 1); // overlapped with the pipes drawing frame n
        p.wait();
        stats[n].has_texels = true;
        for (std::size_t i = 0; i < p.slots.size(); ++i) {
            partials[i] = p.slots[i].partial;
            stats[n].texels += p.slots[i].stats;
        }
        pending = true;
    }
    if (pending) composite(cameras.size() - 1);
}

FrameStats GlRenderer::render(const Camera& camera, Image& out) {
    FrameStats result;
    render_sequence({camera}, [&](std::size_t, const Image& image, const FrameStats& s) {
        out = image;
        result = s;
    });
    return result;
}

} // namespace lumigraph
