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
#include <optional>

namespace lumigraph {

namespace {
double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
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
                                         const RenderOptions& options, WorkerPool& pool)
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
    world.agree_on([&] { m_light_field = read_light_field_share(path, m_share->owned, pool.thread_count()); });

    // sw's resolution rule reads every node: each rank contributes its nodes' subsets (zero elsewhere). The other
    // methods have no such rule.
    if (method == "sw")
        for (const Slab& slab : m_light_field.slabs()) {
            std::vector<Rgba8> samples = detail::node_contrast_samples(slab);
            MPI_Allreduce(MPI_IN_PLACE, samples.data(), int(samples.size() * sizeof(Rgba8)), MPI_BYTE, MPI_BOR,
                          MPI_COMM_WORLD);
            m_share->node_contrasts.push_back(detail::node_contrast_of_samples(slab.geometry(), samples));
        }

    RenderOptions mine = options;
    mine.share = m_share;
    world.agree_on([&] { m_renderer = make_renderer(method, m_light_field, mine, pool); });
}

DistributedFrame DistributedRenderer::render(const Camera& camera, Image& out) {
    using clock = std::chrono::steady_clock;
    DistributedFrame f;
    const auto start = clock::now();
    std::vector<SumImage> sums;
    FrameStats method_stats;
    m_world.agree_on([&] { sums = m_renderer->render_sums(camera, method_stats); });
    f.render_ms = ms_since(start);

    std::vector<Image> resolved(sums.size());
    std::int64_t covered = 0;
    for (std::size_t n = 0; n < sums.size(); ++n) {
        if (sums[n].width == 0 || sums[n].height == 0) continue;
        const CompositeTimes t = composite_sums(m_world, sums[n], resolved[n]);
        f.composite.reduce_ms += t.reduce_ms;
        f.composite.resolve_ms += t.resolve_ms;
        f.composite.gather_ms += t.gather_ms;
        f.composite.bytes_sent += t.bytes_sent;
        covered += t.covered;
    }
    sums.clear();

    const auto finish_start = clock::now();
    if (m_world.rank() == 0) f.stats.covered = m_renderer->finish_sums(camera, resolved, covered, out);
    f.finish_ms = ms_since(finish_start);

    // The slowest rank sets the pace: its render and compositing times, to rank 0.
    double mine[2] = {f.render_ms, f.composite.reduce_ms + f.composite.resolve_ms + f.composite.gather_ms};
    double most[2] = {0, 0};
    MPI_Reduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    f.stats.pixels = std::int64_t(camera.width) * camera.height;
    f.stats.milliseconds = ms_since(start);
    f.stats.counters.add("render_ms", f.render_ms);
    f.stats.counters.add("composite_ms", f.composite.reduce_ms + f.composite.resolve_ms);
    f.stats.counters.add("gather_ms", f.composite.gather_ms);
    f.stats.counters.add("finish_ms", f.finish_ms);
    f.stats.counters.add("render_ms_max", most[0]);
    f.stats.counters.add("composite_ms_max", most[1]);
    for (const auto& [name, value] : method_stats.counters.entries()) f.stats.counters.add(name, value);
    return f;
}

} // namespace lumigraph
