// SPDX-License-Identifier: MIT
// `gl`: pipe threads driven frame by frame, partial images composited while the next frame renders.
#include "lumigraph/render/gl/gl_renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/hilbert.h"
#include "lumigraph/parallel/node_assignment.h"
#include "lumigraph/render/cpu/depth_film.h"
#include "lumigraph/render/gl/compositor.h"
#include "lumigraph/render/gl/gl_pipe.h"
#include "lumigraph/render/tiled/texel_stats.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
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

/// The pipes' nodes: every node dealt along the Hilbert curve, or with a share only the share's nodes, dealt along
/// the curve among themselves (so every pipe gets its part of them); -1 where no pipe draws the node.
std::vector<std::vector<int>> pipe_assignment(const LightField& lf, const NodeShare* share, int pipes) {
    if (!share) return hilbert_node_assignment(geometries_of(lf), pipes);
    std::vector<std::vector<int>> out;
    for (std::size_t si = 0; si < lf.slabs().size(); ++si) {
        const SlabGeometry& g = lf.slabs()[si].geometry();
        const std::vector<int> rank = hilbert_ranks(g.ns, g.nt);
        std::vector<int> order(rank.size());
        for (std::size_t n = 0; n < rank.size(); ++n) order[std::size_t(rank[n])] = int(n);
        std::vector<int> pipe(rank.size(), -1);
        int dealt = 0;
        for (const int n : order)
            if (share->owns(si, std::size_t(n))) pipe[std::size_t(n)] = dealt++ % pipes;
        out.push_back(std::move(pipe));
    }
    return out;
}
/// The tiles a node image is cut into; the depth path's lookups leave a plain lookup's tile, so it takes whole images.
int tiles_of(const GlOptions& gl, const RenderOptions& options) {
    if (options.depth == DepthSource::stored && gl.tiles != 1)
        fail("gl --depth stored: tiles {} (option tiles): the depth path draws whole node images, tiles must be 1 "
             "(depth-corrected lookups leave a plain lookup's tile)",
             gl.tiles);
    return gl.tiles;
}

/// Whether every sample of every slab has alpha 255 (then the filtered path carries the weight in alpha).
bool every_sample_opaque(const LightField& light_field) {
    for (const Slab& slab : light_field.slabs()) {
        const SlabGeometry& g = slab.geometry();
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                const Rgba8* image = slab.node_image(i, k);
                std::uint8_t all = 255;
                for (std::size_t n = 0; n < g.node_pixels(); ++n) all &= image[n].a;
                if (all != 255) return false;
            }
    }
    return true;
}
} // namespace

MethodSpec gl_method() {
    MethodSpec m;
    m.name = "gl";
    m.summary = "object order: per-node basis pieces drawn through OpenGL, tiled textures, pipes (paper 4.2)";
    m.options = GlOptions::specs();
    m.make = [](const LightField& lf, const RenderOptions& o, WorkerPool& pool) {
        return std::make_unique<GlRenderer>(lf, o, pool);
    };
    return m;
}

struct GlRenderer::Frame {
    enum class State { posted, read_back, composited };
    Camera camera;
    std::chrono::steady_clock::time_point start;
    State state = State::posted;
    std::vector<detail::PartialImage> partials;
    TexelStats texels;
    double pipe_ms = 0; ///< the slowest pipe's rendering of this frame, read-back included
    /// The depth path's film of this frame (read by the pipes until it is read back, then by the compositing).
    std::shared_ptr<const DepthFilm> film;
    double film_ms = 0;
    FrameStats stats;
    Image image;
};

/// One thread per pipe; the master posts a frame number and camera, each pipe renders and publishes its partial.
struct GlRenderer::Pipes {
    struct Slot {
        std::thread thread;
        detail::PartialImage partial;
        TexelStats stats;
        double ms = 0; ///< the pipe's last frame: planning, drawing and the read-back it waits for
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
    bool sums = false; ///< the posted frame is for render_sums (both targets: the weight apart from alpha)
    const DepthFilm* film = nullptr; ///< the posted frame's depth film (the depth path)

    void run(GlRenderer& r, int pipe) {
        std::unique_ptr<detail::GlPipe> gl;
        try {
            gl = std::make_unique<detail::GlPipe>(r.m_light_field, r.m_basis, r.m_gl, r.m_layout, r.m_assignment, pipe,
                                                  r.m_opaque, r.m_depth);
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
            const DepthFilm* frame_film = nullptr;
            bool weight_in_alpha = false;
            {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return stop || posted > seen; });
                if (stop) break;
                seen = posted;
                c = camera;
                frame_film = film;
                // Not through a lens. Forcing alpha 255 equals the two targets' resolved alpha (render_sums') only
                // while the alpha sums' rounding (2^-13 a node) stays under half a level: so with a basis's <= 16
                // nodes, not with a wide aperture's hundreds to thousands.
                weight_in_alpha = r.m_opaque && !sums && !c.has_lens();
            }
            Slot& s = slots[std::size_t(pipe)];
            s.stats = {};
            const auto start = std::chrono::steady_clock::now();
            try {
                if (!gl) fail("gl: pipe {} has no context", pipe);
                s.partial = gl->render(c, weight_in_alpha, s.stats, frame_film);
            } catch (...) {
                s.error = std::current_exception();
            }
            s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            {
                std::lock_guard lock(mutex);
                ++finished;
            }
            done.notify_all();
        }
    }

    void post(const Camera& c, bool for_sums, const DepthFilm* frame_film) {
        {
            std::lock_guard lock(mutex);
            camera = c;
            sums = for_sums;
            film = frame_film;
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
    : m_light_field(light_field), m_basis(options.basis), m_background(options.background),
      m_gl(GlOptions::from(options.method)), m_pool(pool),
      m_layout(geometries_of(light_field), tiles_of(m_gl, options)),
      m_assignment(pipe_assignment(light_field, options.share.get(), m_gl.pipes)),
      m_depth(options.depth == DepthSource::stored), m_vote_radius(resolved_depth_vote_radius(options, light_field)),
      m_opaque(m_gl.texture_filter && !options.share && !m_depth && every_sample_opaque(light_field)),
      m_pipes(std::make_unique<Pipes>()) {
    if (m_depth && options.share)
        fail("gl --depth stored: partial sums (distributed rendering) have no depth correction yet: render in one "
             "process");
    Pipes& p = *m_pipes;
    p.slots.resize(std::size_t(m_gl.pipes));
    for (int i = 0; i < m_gl.pipes; ++i)
        p.slots[std::size_t(i)].thread = std::thread([this, i] { m_pipes->run(*this, i); });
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

void GlRenderer::wait_for_pipes(Frame& f) {
    Pipes& p = *m_pipes;
    p.wait();
    f.partials.resize(p.slots.size());
    f.pipe_ms = 0;
    for (std::size_t i = 0; i < p.slots.size(); ++i) {
        f.partials[i] = p.slots[i].partial;
        f.texels += p.slots[i].stats;
        f.pipe_ms = std::max(f.pipe_ms, p.slots[i].ms);
    }
    f.state = Frame::State::read_back;
}

void GlRenderer::composite(Frame& f) {
    const auto start = std::chrono::steady_clock::now();
    f.stats.covered = f.film ? detail::composite_depth_partials(f.partials, *f.film, m_background, m_pool, f.image)
                             : detail::composite_partials(f.partials, m_background, m_pool, f.image);
    if (f.film) {
        f.stats.counters.add("depth_film_ms", f.film_ms);
        f.stats.counters.add("voted", double(f.film->voted));
    }
    f.stats.pixels = std::int64_t(f.camera.width) * f.camera.height;
    f.texels.add_to(f.stats.counters);
    // Render-only time (what a viewer waits for) apart from compositing, which overlaps the next frame's drawing.
    f.stats.counters.add("pipe_ms", f.pipe_ms);
    f.stats.counters.add("composite_ms",
                         std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    f.stats.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f.start).count();
    f.partials.clear();
    f.film.reset();
    f.state = Frame::State::composited;
}

std::size_t GlRenderer::in_flight() const {
    return m_frames.size();
}

void GlRenderer::submit(const Camera& camera) {
    submit_frame(camera, false);
}

void GlRenderer::submit_frame(const Camera& camera, bool sums) {
    if (m_frames.size() >= max_in_flight())
        fail("gl: {} frames submitted and not collected, at most {}", m_frames.size(), max_in_flight());
    camera.validate("gl camera");
    Frame f;
    f.camera = camera;
    f.start = std::chrono::steady_clock::now();
    if (m_depth) {
        if (camera.has_lens())
            fail("gl --depth stored has no lens yet (focal plane {}, aperture {}): the depth maps set each ray's focus",
                 camera.focal_plane_z, camera.aperture);
        // On the pool while the pipes may still draw the frame before (whose compositing waits for collect()).
        f.film = std::make_shared<const DepthFilm>(depth_film(m_light_field, m_vote_radius, camera, m_pool));
        f.film_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f.start).count();
    }
    if (!m_frames.empty()) {
        // The pipes take one frame at a time; the one they hold must be read back before the next is posted.
        Frame& last = m_frames.back();
        if (last.state == Frame::State::posted) wait_for_pipes(last);
        // A size change re-allocates the pipes' buffers: composite what they hold first.
        if (last.state == Frame::State::read_back &&
            (camera.width != last.camera.width || camera.height != last.camera.height))
            composite(last);
    }
    const DepthFilm* film = f.film.get();
    m_frames.push_back(std::move(f));
    m_pipes->post(camera, sums, film);
}

bool GlRenderer::collect(Image& out, FrameStats& stats) {
    if (m_frames.empty()) return false;
    Frame& f = m_frames.front();
    if (f.state == Frame::State::posted) wait_for_pipes(f);
    if (f.state == Frame::State::read_back) composite(f); // overlapped with the pipes drawing the next frame, if any
    out = std::move(f.image);
    stats = std::move(f.stats);
    m_frames.erase(m_frames.begin());
    return true;
}

FrameStats GlRenderer::render(const Camera& camera, Image& out) {
    submit(camera);
    FrameStats stats;
    // Every frame before this one was collected or is collected first: render() returns this camera's frame.
    while (collect(out, stats)) {
    }
    return stats;
}

std::vector<SumImage> GlRenderer::render_sums(const Camera& camera, FrameStats& stats) {
    if (!m_frames.empty()) fail("gl: render_sums with {} frames in flight", m_frames.size());
    if (m_depth) fail("gl: partial sums (distributed rendering) have no depth correction yet: render in one process");
    submit_frame(camera, true);
    Frame& f = m_frames.back();
    wait_for_pipes(f);
    const int width = camera.width, height = camera.height;
    std::vector<SumImage> sums;
    sums.push_back(SumImage::zeros(SumForm::q12, 5, width, height, m_background));
    SumImage& s = sums[0];
    const int workers = m_pool.thread_count();
    m_pool.run([&](int worker) {
        const int y0 = height * worker / workers, y1 = height * (worker + 1) / workers;
        for (int y = y0; y < y1; ++y) {
            std::uint32_t* row = s.row(y);
            const std::size_t w = std::size_t(width);
            for (const detail::PartialImage& p : f.partials) {
                // Multiples of 2^-12: exact in the integer form.
                const float* color = p.color + std::size_t(y) * w * 4;
                const float* weight = p.weight + std::size_t(y) * w;
                for (std::size_t x = 0; x < w; ++x) {
                    for (std::size_t k = 0; k < 4; ++k)
                        row[k * w + x] += std::uint32_t(std::int32_t(color[x * 4 + k] * gl_fixed_point_scale));
                    row[4 * w + x] += std::uint32_t(std::int32_t(weight[x] * gl_fixed_point_scale));
                }
            }
        }
    });
    stats = {};
    stats.pixels = std::int64_t(width) * height;
    f.texels.add_to(stats.counters);
    stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f.start).count();
    m_frames.clear();
    return sums;
}

} // namespace lumigraph
