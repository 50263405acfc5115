// SPDX-License-Identifier: MIT
// The distributed renderer: shares, agreement, sums, compositing, finish on rank 0.
#include "lumigraph/distributed/distributed_renderer.h"

#include "lumigraph/io/container.h"
#include "lumigraph/parallel/node_assignment.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/renderer_registry.h"

#include <mpi.h>

#include <chrono>
#include <cstring>
#include <ctime>
#include <future>
#include <optional>

namespace lumigraph {

namespace {
double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

/// CPU time of this process so far (every thread), ms: what a rank's render costs however often the scheduler parks
/// it (ranks oversubscribing cores).
double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

/// Every rank's geometry must be the same light field's: compares counts and extents through a min/max reduction.
void check_same_light_field(const MpiWorld& world, const ContainerInfo& info, const std::string& path) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
    for (const SlabGeometry& g : info.slabs) {
        for (const int v : {g.ns, g.nt, g.nu, g.nv}) mix(std::uint64_t(v));
        for (const double v : {g.st.x0, g.st.x1, g.st.y0, g.st.y1, g.uv.x0, g.uv.x1, g.uv.y0, g.uv.y1, g.st_z}) {
            std::uint64_t bits = 0;
            std::memcpy(&bits, &v, sizeof bits);
            mix(bits);
        }
    }
    std::uint64_t lo = 0, hi = 0;
    MPI_Allreduce(&h, &lo, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&h, &hi, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
    world.agree(lo == hi ? std::nullopt
                         : std::optional<std::string>(fmt::format(
                               "{}: not the same light field on every rank (slab geometry differs)", path)));
}
} // namespace

DistributedRenderer::DistributedRenderer(const MpiWorld& world, const std::string& path, const std::string& method,
                                         const RenderOptions& options, WorkerPool& pool, std::uint64_t memory_limit)
    : m_world(world), m_share(std::make_shared<NodeShare>()) {
    ContainerInfo info;
    world.agree_on([&] { info = read_container_info(path); });
    check_same_light_field(world, info, path);

    // This rank's nodes, then only their samples.
    const std::vector<std::vector<int>> owner = sample_balanced_node_assignment(info.slabs, world.size());
    for (std::size_t s = 0; s < owner.size(); ++s) {
        std::vector<std::uint8_t> mine(owner[s].size());
        for (std::size_t n = 0; n < mine.size(); ++n) {
            mine[n] = owner[s][n] == world.rank();
            m_share_samples += mine[n] ? info.slabs[s].node_pixels() : 0;
        }
        m_total_samples += info.slabs[s].sample_count();
        m_share->owned.push_back(std::move(mine));
    }
    world.agree_on(
        [&] { m_light_field = read_light_field_share(path, m_share->owned, pool.thread_count(), memory_limit); });

    // sw's resolution rule reads every node: each rank contributes its nodes' subsets (zero elsewhere) and its nodes'
    // integer sum of squared second differences (zero elsewhere). The other methods have no such rule. (The curvature
    // counts only through a lens, which partial sums refuse for now: it is kept so a share's contrast is the whole's.)
    if (method == "sw")
        for (const Slab& slab : m_light_field.slabs()) {
            std::vector<Rgba8> samples = detail::node_contrast_samples(slab);
            MPI_Allreduce(MPI_IN_PLACE, samples.data(), int(samples.size() * sizeof(Rgba8)), MPI_BYTE, MPI_BOR,
                          MPI_COMM_WORLD);
            std::uint64_t squares = detail::uv_curvature_squares(slab);
            MPI_Allreduce(MPI_IN_PLACE, &squares, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
            m_share->contrasts.push_back({detail::node_contrast_of_samples(slab.geometry(), samples),
                                          detail::uv_curvature_of_squares(slab.geometry(), squares)});
        }

    RenderOptions mine = options;
    mine.share = m_share;
    world.agree_on([&] { m_renderer = make_renderer(method, m_light_field, mine, pool); });
}

std::vector<SumImage> DistributedRenderer::render_partial(const Camera& camera, FrameStats& method_stats) {
    std::vector<SumImage> sums;
    m_world.agree_on([&] {
        const double cpu = process_cpu_ms();
        sums = m_renderer->render_sums(camera, method_stats);
        method_stats.counters.add("render_cpu_ms", process_cpu_ms() - cpu);
    });
    return sums;
}

DistributedRenderer::Composited DistributedRenderer::composite(std::vector<SumImage>& sums) {
    Composited c;
    c.resolved.resize(sums.size());
    for (std::size_t n = 0; n < sums.size(); ++n) {
        if (sums[n].width == 0 || sums[n].height == 0) continue;
        const CompositeTimes t = m_compositor.composite(m_world, sums[n], c.resolved[n]);
        c.times.reduce_ms += t.reduce_ms;
        c.times.resolve_ms += t.resolve_ms;
        c.times.gather_ms += t.gather_ms;
        c.times.bytes_sent += t.bytes_sent;
        c.covered += t.covered;
    }
    return c;
}

DistributedFrame DistributedRenderer::finish(const Camera& camera, Composited& c, double render_ms,
                                             const FrameStats& method_stats, Image& out) {
    DistributedFrame f;
    f.render_ms = render_ms;
    f.composite = c.times;
    const auto finish_start = std::chrono::steady_clock::now();
    if (m_world.rank() == 0) f.stats.covered = m_renderer->finish_sums(camera, c.resolved, c.covered, out);
    f.finish_ms = ms_since(finish_start);

    // The slowest rank sets the pace: its render and compositing times, to rank 0.
    double mine[3] = {f.render_ms, f.composite.reduce_ms + f.composite.resolve_ms + f.composite.gather_ms,
                      method_stats.counters.get("render_cpu_ms")};
    double most[3] = {0, 0, 0};
    MPI_Reduce(mine, most, 3, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    f.stats.pixels = std::int64_t(camera.width) * camera.height;
    f.stats.counters.add("render_ms", f.render_ms);
    f.stats.counters.add("composite_ms", f.composite.reduce_ms + f.composite.resolve_ms);
    f.stats.counters.add("gather_ms", f.composite.gather_ms);
    f.stats.counters.add("finish_ms", f.finish_ms);
    f.stats.counters.add("render_ms_max", most[0]);
    f.stats.counters.add("composite_ms_max", most[1]);
    f.stats.counters.add("render_cpu_ms_max", most[2]);
    for (const auto& [name, value] : method_stats.counters.entries()) f.stats.counters.add(name, value);
    return f;
}

DistributedFrame DistributedRenderer::render(const Camera& camera, Image& out) {
    const auto start = std::chrono::steady_clock::now();
    FrameStats method_stats;
    std::vector<SumImage> sums = render_partial(camera, method_stats);
    const double render_ms = ms_since(start);
    Composited c = composite(sums);
    DistributedFrame f = finish(camera, c, render_ms, method_stats, out);
    f.stats.milliseconds = ms_since(start);
    return f;
}

void DistributedRenderer::render_sequence(const std::vector<Camera>& cameras, const FrameSink& sink) {
    using clock = std::chrono::steady_clock;
    // Frame n's compositing in flight while frame n + 1 renders. Only the compositing thread uses the compositing
    // communicator, and only one frame at a time, in frame order on every rank.
    struct InFlight {
        std::size_t index = 0;
        std::future<Composited> composited;
        double render_ms = 0;
        FrameStats method_stats;
    };
    const bool overlap = m_world.compositing_thread_allowed();
    const std::launch policy = overlap ? std::launch::async : std::launch::deferred;
    std::optional<InFlight> in_flight;
    Image frame;
    auto last_delivery = clock::now();
    auto deliver = [&](InFlight& done) {
        Composited c = done.composited.get();
        DistributedFrame f = finish(cameras[done.index], c, done.render_ms, done.method_stats, frame);
        f.stats.milliseconds = ms_since(last_delivery);
        sink(done.index, frame, f);
        last_delivery = clock::now();
    };
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        InFlight next;
        next.index = i;
        const auto start = clock::now();
        // If this throws, in_flight's future waits for its compositing, which every rank has started.
        std::vector<SumImage> sums = render_partial(cameras[i], next.method_stats);
        next.render_ms = ms_since(start);
        if (in_flight) deliver(*in_flight);
        next.composited = std::async(policy, [this, sums = std::move(sums)]() mutable { return composite(sums); });
        in_flight = std::move(next);
        if (!overlap) {
            // No compositing thread: composite (deferred, on this thread) and deliver now, frame by frame.
            deliver(*in_flight);
            in_flight.reset();
        }
    }
    if (in_flight) deliver(*in_flight);
}

} // namespace lumigraph
