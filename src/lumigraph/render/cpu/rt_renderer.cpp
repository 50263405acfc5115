// SPDX-License-Identifier: MIT
// `rt`: the master fills a per-frame queue of film-plane blocks; the pool's workers take them in guided chunks.
#include "lumigraph/render/cpu/rt_renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/render/cpu/cpu_options.h"
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/simd_limit.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace lumigraph {

MethodSpec rt_method() {
    MethodSpec m;
    m.name = "rt";
    m.summary = "image order: ray/two-plane intersection per pixel, film blocks from a guided queue (paper 4.1)";
    m.options = {detail::texel_windows_option()};
    m.make = [](const LightField& lf, const RenderOptions& o, WorkerPool& pool) {
        return std::make_unique<RtRenderer>(lf, o, pool);
    };
    return m;
}

RtRenderer::RtRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool)
    : m_light_field(light_field), m_options(options), m_pool(pool) {
    apply_simd_limit_from_environment();
    m_options.method = resolve_method_options("rt", {detail::texel_windows_option()}, options.method);
    m_options.depth_vote_radius = resolved_depth_vote_radius(options, light_field);
    m_texel_windows = m_options.method.get_flag("windows");
    for (const Slab& s : light_field.slabs())
        if (std::max(s.geometry().sample_count(), s.stored_texels()) >
            std::size_t(std::numeric_limits<std::int32_t>::max()))
            fail("rt: a slab of {} samples exceeds the 2^31 that 32-bit gather indices reach",
                 s.geometry().sample_count());
}

namespace {

using Clock = std::chrono::steady_clock;

/// Runs block(x0, x1, y0, y1, worker) over the film's blocks, taken from a guided queue (paper 4.1).
template <class Block> GuidedForResult for_each_film_block(WorkerPool& pool, const Camera& camera, Block&& block) {
    const int bw = RtRenderer::block_width, bh = RtRenderer::block_height;
    const int blocks_x = (camera.width + bw - 1) / bw, blocks_y = (camera.height + bh - 1) / bh;
    return guided_for(pool, std::size_t(blocks_x) * std::size_t(blocks_y), [&](std::size_t b, int worker) {
        const int x0 = int(b % std::size_t(blocks_x)) * bw, y0 = int(b / std::size_t(blocks_x)) * bh;
        block(x0, std::min(x0 + bw, camera.width), y0, std::min(y0 + bh, camera.height), worker);
    });
}

/// A frame's statistics: its pixels, what the workers covered and fetched, its blocks and time since `start`.
FrameStats frame_stats(const Camera& camera, const detail::FetchCounts& all, const GuidedForResult& run,
                       Clock::time_point start, bool fetch_counters) {
    FrameStats stats;
    stats.pixels = std::int64_t(camera.width) * camera.height;
    stats.covered = all.covered;
    stats.counters.add("blocks", double(run.finished));
    if (fetch_counters) {
        stats.counters.add("simd_vectors", double(all.vectors));
        stats.counters.add("windowed_vectors", double(all.windowed));
    }
    stats.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return stats;
}

} // namespace

FrameStats RtRenderer::render(const Camera& camera, Image& out) {
    const auto start = Clock::now();
    camera.validate("rt camera");
    if (out.width() != camera.width || out.height() != camera.height) out = Image(camera.width, camera.height);
    detail::RtFrame frame =
        detail::make_rt_frame(m_light_field, camera, m_options.basis, pack_rgba(m_options.background));
    frame.texel_windows = m_texel_windows;

    if (m_options.depth == DepthSource::stored) return render_with_depth(camera, out, start);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.data());
    std::vector<detail::FetchCounts> fetches(std::size_t(m_pool.thread_count()));
    const GuidedForResult run = for_each_film_block(m_pool, camera, [&](int x0, int x1, int y0, int y1, int worker) {
        fetches[std::size_t(worker)] += detail::rt_render_block(frame, x0, x1, y0, y1, pixels);
    });
    return frame_stats(camera, detail::FetchCounts::sum(fetches), run, start, true);
}

FrameStats RtRenderer::render_with_depth(const Camera& camera, Image& out, Clock::time_point start) {
    if (camera.has_lens())
        fail("rt --depth stored has no lens yet (focal plane {}, aperture {}): the depth maps set each ray's focus",
             camera.focal_plane_z, camera.aperture);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.data());
    const std::uint32_t background = pack_rgba(m_options.background);
    std::vector<detail::FetchCounts> covered(std::size_t(m_pool.thread_count()));
    const GuidedForResult run = for_each_film_block(m_pool, camera, [&](int x0, int x1, int y0, int y1, int worker) {
        covered[std::size_t(worker)].covered += reconstruct_block_with_depth(
            m_light_field, m_options.basis, m_options.depth_vote_radius, camera, background, x0, x1, y0, y1, pixels);
    });
    return frame_stats(camera, detail::FetchCounts::sum(covered), run, start, false);
}

std::vector<SumImage> RtRenderer::render_sums(const Camera& camera, FrameStats& stats) {
    const auto start = Clock::now();
    camera.validate("rt camera");
    if (m_options.depth == DepthSource::stored || camera.has_lens())
        fail("rt: partial sums (distributed rendering) have no lens or depth correction yet: render in one process");
    detail::RtFrame frame =
        detail::make_rt_frame(m_light_field, camera, m_options.basis, pack_rgba(m_options.background));
    frame.texel_windows = m_texel_windows;
    if (m_options.share)
        for (std::size_t n = 0; n < frame.slabs.size(); ++n) frame.slabs[n].owned = m_options.share->owned[n].data();
    std::vector<SumImage> sums;
    sums.push_back(SumImage::zeros(SumForm::q15, 2, camera.width, camera.height, m_options.background, true));
    std::uint32_t* words = sums[0].words.data();
    std::uint8_t* coverage = sums[0].coverage.data();
    std::vector<detail::FetchCounts> fetches(std::size_t(m_pool.thread_count()));
    const GuidedForResult run = for_each_film_block(m_pool, camera, [&](int x0, int x1, int y0, int y1, int worker) {
        fetches[std::size_t(worker)] += detail::rt_sum_block(frame, x0, x1, y0, y1, words, coverage);
    });
    stats = frame_stats(camera, detail::FetchCounts::sum(fetches), run, start, true);
    return sums;
}

} // namespace lumigraph
