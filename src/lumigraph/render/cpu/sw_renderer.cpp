// SPDX-License-Identifier: MIT
// `sw`: the master fills a queue of intermediate tiles (every slab's contributing ST region), the pool reconstructs
// them in guided chunks; then a second queue of film blocks warps the intermediates onto the film.
#include "lumigraph/render/cpu/sw_renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_queue.h"
#include "lumigraph/render/cpu/sw_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace lumigraph {

SwRenderer::SwRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool)
    : m_light_field(light_field), m_options(options), m_pool(pool), m_intermediates(std::size_t(light_field.slab_count())) {
    if (!(std::isfinite(options.sw_scale) && options.sw_scale >= 1.0 / 16 && options.sw_scale <= 16))
        fail("--sw-scale {} is outside [1/16, 16]", options.sw_scale);
    for (const Slab& s : light_field.slabs())
        if (s.geometry().sample_count() > std::size_t(std::numeric_limits<std::int32_t>::max()))
            fail("sw: a slab of {} samples exceeds the 2^31 that 32-bit gather indices reach", s.geometry().sample_count());
}

const Image* SwRenderer::intermediate() const {
    return m_shown < 0 ? nullptr : &m_intermediates[std::size_t(m_shown)];
}

FrameStats SwRenderer::render(const Camera& camera, Image& out) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    camera.validate("sw camera");
    if (out.width() != camera.width || out.height() != camera.height) out = Image(camera.width, camera.height);
    const Rgba8 bg = m_options.background;
    const std::uint32_t background = bg.r | (bg.g << 8) | (bg.b << 16) | (std::uint32_t(bg.a) << 24);
    detail::SwFrame frame = detail::make_sw_frame(m_light_field, camera, m_options.basis, background, m_options.sw_scale);
    frame.rt.texel_windows = m_options.texel_windows;

    // Intermediate tiles of every slab, numbered slab by slab.
    FrameStats stats;
    std::vector<std::size_t> first_tile{0};
    std::vector<int> tiles_x;
    m_shown = -1;
    for (std::size_t n = 0; n < frame.slabs.size(); ++n) {
        detail::SwSlabSetup& w = frame.slabs[n];
        int tx = 0, ty = 0;
        if (w.width > 0) {
            Image& img = m_intermediates[n];
            if (img.width() != w.width || img.height() != w.height) img = Image(w.width, w.height);
            w.pixels = reinterpret_cast<std::uint32_t*>(img.data());
            tx = (w.width + tile_width - 1) / tile_width;
            ty = (w.height + tile_height - 1) / tile_height;
            stats.intermediate_texels += (long long)w.width * w.height;
            if (m_shown < 0) m_shown = int(n);
        }
        tiles_x.push_back(tx);
        first_tile.push_back(first_tile.back() + std::size_t(tx) * std::size_t(ty));
    }
    stats.blocks_per_worker.assign(std::size_t(m_pool.thread_count()), 0);

    std::vector<detail::FetchCounts> fetches(std::size_t(m_pool.thread_count())); // per worker: no sharing
    GuidedQueue tiles(first_tile.back(), m_pool.thread_count());
    m_pool.run([&](int worker) {
        std::size_t begin, end;
        while (tiles.take(begin, end)) {
            for (std::size_t b = begin; b < end; ++b) {
                const auto it = std::upper_bound(first_tile.begin(), first_tile.end(), b);
                const int slab = int(it - first_tile.begin()) - 1;
                const detail::SwSlabSetup& w = frame.slabs[std::size_t(slab)];
                const std::size_t local = b - first_tile[std::size_t(slab)];
                const int x0 = int(local % std::size_t(tiles_x[std::size_t(slab)])) * tile_width;
                const int y0 = int(local / std::size_t(tiles_x[std::size_t(slab)])) * tile_height;
                fetches[std::size_t(worker)] += detail::sw_reconstruct_block(
                    frame, slab, x0, std::min(x0 + tile_width, w.width), y0, std::min(y0 + tile_height, w.height));
            }
            stats.blocks_per_worker[std::size_t(worker)] += int(end - begin);
        }
    });
    const auto middle = clock::now();

    const int blocks_x = (camera.width + block_width - 1) / block_width;
    const int blocks_y = (camera.height + block_height - 1) / block_height;
    GuidedQueue blocks(std::size_t(blocks_x) * std::size_t(blocks_y), m_pool.thread_count());
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.data());
    m_pool.run([&](int worker) {
        std::size_t begin, end;
        while (blocks.take(begin, end)) {
            for (std::size_t b = begin; b < end; ++b) {
                const int x0 = int(b % std::size_t(blocks_x)) * block_width;
                const int y0 = int(b / std::size_t(blocks_x)) * block_height;
                fetches[std::size_t(worker)] += detail::sw_warp_block(
                    frame, x0, std::min(x0 + block_width, camera.width), y0, std::min(y0 + block_height, camera.height), pixels);
            }
            stats.blocks_per_worker[std::size_t(worker)] += int(end - begin);
        }
    });
    const auto done = clock::now();
    for (const detail::FetchCounts& c : fetches) {
        stats.simd_vectors += c.vectors;
        stats.windowed_vectors += c.windowed;
    }
    stats.intermediate_ms = std::chrono::duration<double, std::milli>(middle - start).count();
    stats.warp_ms = std::chrono::duration<double, std::milli>(done - middle).count();
    stats.milliseconds = std::chrono::duration<double, std::milli>(done - start).count();
    return stats;
}

} // namespace lumigraph
