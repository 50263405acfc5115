// SPDX-License-Identifier: MIT
// `rt`: the master fills a per-frame queue of film-plane blocks; the pool's workers take them in guided chunks.
#include "lumigraph/render/cpu/rt_renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_queue.h"
#include "lumigraph/render/cpu/rt_frame.h"

#include <chrono>
#include <limits>

namespace lumigraph {

RtRenderer::RtRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool)
    : m_light_field(light_field), m_options(options), m_pool(pool) {
    for (const Slab& s : light_field.slabs())
        if (s.geometry().sample_count() > std::size_t(std::numeric_limits<std::int32_t>::max()))
            fail("rt: a slab of {} samples exceeds the 2^31 that 32-bit gather indices reach", s.geometry().sample_count());
}

FrameStats RtRenderer::render(const Camera& camera, Image& out) {
    const auto start = std::chrono::steady_clock::now();
    camera.validate("rt camera");
    if (out.width() != camera.width || out.height() != camera.height) out = Image(camera.width, camera.height);
    const Rgba8 bg = m_options.background;
    const std::uint32_t background = bg.r | (bg.g << 8) | (bg.b << 16) | (std::uint32_t(bg.a) << 24);
    detail::RtFrame frame = detail::make_rt_frame(m_light_field, camera, m_options.basis, background);
    frame.texel_windows = m_options.texel_windows;

    const int blocks_x = (camera.width + block_width - 1) / block_width;
    const int blocks_y = (camera.height + block_height - 1) / block_height;
    GuidedQueue queue(std::size_t(blocks_x) * blocks_y, m_pool.thread_count());
    FrameStats stats;
    stats.blocks_per_worker.assign(m_pool.thread_count(), 0);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.data());
    std::vector<detail::FetchCounts> fetches(std::size_t(m_pool.thread_count()));
    m_pool.run([&](int worker) {
        std::size_t begin, end;
        int done = 0;
        while (queue.take(begin, end)) {
            for (std::size_t b = begin; b < end; ++b) {
                const int bx = int(b % blocks_x), by = int(b / blocks_x);
                const int x0 = bx * block_width, y0 = by * block_height;
                fetches[std::size_t(worker)] += detail::rt_render_block(
                    frame, x0, std::min(x0 + block_width, camera.width), y0, std::min(y0 + block_height, camera.height), pixels);
            }
            done += int(end - begin);
        }
        stats.blocks_per_worker[worker] = done;
    });
    for (const detail::FetchCounts& c : fetches) {
        stats.simd_vectors += c.vectors;
        stats.windowed_vectors += c.windowed;
    }
    stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

} // namespace lumigraph
