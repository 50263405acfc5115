// SPDX-License-Identifier: MIT
// `sw`: the master fills a queue of intermediate tiles (every slab's contributing ST region), the pool reconstructs
// them in guided chunks; then a second queue of film blocks warps the intermediates onto the film.
#include "lumigraph/render/cpu/sw_renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/render/cpu/cpu_options.h"
#include "lumigraph/render/cpu/simd_limit.h"
#include "lumigraph/render/cpu/sw_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace lumigraph {

namespace {
std::vector<OptionSpec> sw_options() {
    return {{"sw-scale", "sw: multiplies the intermediate resolution its rule picks (docs/architecture.md)",
             OptionSpec::Kind::real, 1.0, 1.0 / 16, 16},
            detail::texel_windows_option()};
}
} // namespace

MethodSpec sw_method() {
    MethodSpec m;
    m.name = "sw";
    m.summary = "shear-warp: reconstruct on each slab's ST plane, then one 2D warp to the film (paper 4.1)";
    m.options = sw_options();
    m.layers = {"intermediate"};
    m.make = [](const LightField& lf, const RenderOptions& o, WorkerPool& pool) {
        return std::make_unique<SwRenderer>(lf, o, pool);
    };
    return m;
}

SwRenderer::SwRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool)
    : SwRenderer(light_field, options, pool, {}) {}

SwRenderer::SwRenderer(const LightField& light_field, const RenderOptions& options, WorkerPool& pool,
                       std::vector<SlabContrast> contrasts)
    : m_light_field(light_field), m_options(options), m_contrasts(std::move(contrasts)), m_pool(pool),
      m_intermediates(std::size_t(light_field.slab_count())) {
    const bool measure = m_contrasts.empty();
    apply_simd_limit_from_environment();
    m_options.method = resolve_method_options("sw", sw_options(), options.method);
    m_options.depth_vote_radius = resolved_depth_vote_radius(options, light_field);
    m_scale = m_options.method.get("sw-scale");
    m_texel_windows = m_options.method.get_flag("windows");
    for (const Slab& s : light_field.slabs()) {
        if (std::max(s.geometry().sample_count(), s.stored_texels()) >
            std::size_t(std::numeric_limits<std::int32_t>::max()))
            fail("sw: a slab of {} samples exceeds the 2^31 that 32-bit gather indices reach",
                 s.geometry().sample_count());
        if (measure && !options.share) m_contrasts.push_back(detail::slab_contrast(s));
    }
    if (options.share) {
        if (options.share->contrasts.size() != light_field.slabs().size())
            fail("sw: a node share needs the contrast of each of the {} slabs, got {}", light_field.slab_count(),
                 options.share->contrasts.size());
        m_contrasts = options.share->contrasts;
    }
}

const Image* SwRenderer::layer(std::string_view name) const {
    return name != "intermediate" || m_shown < 0 ? nullptr : &m_intermediates[std::size_t(m_shown)];
}

struct SwRenderer::Phases {
    std::chrono::steady_clock::time_point start, middle; ///< the frame's start, the reconstruction's end
    detail::SwFrame frame;
    std::vector<detail::FetchCounts> fetches; ///< per worker: no sharing
    std::size_t tiles = 0;
    long long intermediate_texels = 0;
    double intermediate_ms = 0;
};

SwRenderer::Phases SwRenderer::reconstruct(const Camera& camera, std::vector<SumImage>* sums) {
    using clock = std::chrono::steady_clock;
    Phases p;
    p.start = clock::now();
    camera.validate("sw camera");
    const bool depth = m_options.depth == DepthSource::stored;
    if (depth && camera.has_lens())
        fail("sw --depth stored has no lens yet (focal plane {}, aperture {}): the depth maps set each ray's focus",
             camera.focal_plane_z, camera.aperture);
    if (depth && sums)
        fail("sw: partial sums (distributed rendering) have no depth correction yet: render in one process");
    p.frame = detail::make_sw_frame(m_light_field, camera, m_options.basis, pack_rgba(m_options.background), m_scale,
                                    m_contrasts, depth);
    detail::SwFrame& frame = p.frame;
    frame.vote_radius = m_options.depth_vote_radius;
    frame.rt.texel_windows = m_texel_windows;
    if (sums && m_options.share)
        for (std::size_t n = 0; n < frame.rt.slabs.size(); ++n)
            frame.rt.slabs[n].owned = m_options.share->owned[n].data();
    p.fetches.resize(std::size_t(m_pool.thread_count()));

    // Intermediate tiles of every slab, numbered slab by slab.
    std::vector<std::size_t> first_tile{0};
    std::vector<int> tiles_x;
    m_shown = -1;
    if (sums) sums->assign(frame.slabs.size(), SumImage{});
    for (std::size_t n = 0; n < frame.slabs.size(); ++n) {
        detail::SwSlabSetup& w = frame.slabs[n];
        int tx = 0, ty = 0;
        if (w.width > 0) {
            if (sums) {
                (*sums)[n] = SumImage::zeros(SumForm::q15, 2, w.width, w.height, m_options.background);
                w.sums = (*sums)[n].words.data();
            } else {
                Image& img = m_intermediates[n];
                if (img.width() != w.width || img.height() != w.height) img = Image(w.width, w.height);
                w.pixels = reinterpret_cast<std::uint32_t*>(img.data());
            }
            tx = (w.width + tile_width - 1) / tile_width;
            ty = (w.height + tile_height - 1) / tile_height;
            p.intermediate_texels += detail::reconstructed_texels(w);
            if (m_shown < 0) m_shown = int(n);
        }
        tiles_x.push_back(tx);
        first_tile.push_back(first_tile.back() + std::size_t(tx) * std::size_t(ty));
    }

    const GuidedForResult tiles = guided_for(m_pool, first_tile.back(), [&](std::size_t b, int worker) {
        const auto it = std::upper_bound(first_tile.begin(), first_tile.end(), b);
        const int slab = int(it - first_tile.begin()) - 1;
        const detail::SwSlabSetup& w = frame.slabs[std::size_t(slab)];
        const std::size_t local = b - first_tile[std::size_t(slab)];
        const int x0 = int(local % std::size_t(tiles_x[std::size_t(slab)])) * tile_width;
        const int y0 = int(local / std::size_t(tiles_x[std::size_t(slab)])) * tile_height;
        p.fetches[std::size_t(worker)] += detail::sw_reconstruct_block(
            frame, slab, x0, std::min(x0 + tile_width, w.width), y0, std::min(y0 + tile_height, w.height));
    });
    p.tiles = tiles.finished;
    p.middle = clock::now();
    p.intermediate_ms = std::chrono::duration<double, std::milli>(p.middle - p.start).count();
    return p;
}

FrameStats SwRenderer::warp(const Camera& camera, Phases& p, Image& out) {
    using clock = std::chrono::steady_clock;
    const auto middle = p.middle;
    if (out.width() != camera.width || out.height() != camera.height) out = Image(camera.width, camera.height);
    const int blocks_x = (camera.width + block_width - 1) / block_width;
    const int blocks_y = (camera.height + block_height - 1) / block_height;
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.data());
    const GuidedForResult blocks =
        guided_for(m_pool, std::size_t(blocks_x) * std::size_t(blocks_y), [&](std::size_t b, int worker) {
            const int x0 = int(b % std::size_t(blocks_x)) * block_width,
                      y0 = int(b / std::size_t(blocks_x)) * block_height;
            p.fetches[std::size_t(worker)] +=
                detail::sw_warp_block(p.frame, x0, std::min(x0 + block_width, camera.width), y0,
                                      std::min(y0 + block_height, camera.height), pixels);
        });
    const auto done = clock::now();
    const detail::FetchCounts all = detail::FetchCounts::sum(p.fetches);
    FrameStats stats;
    stats.pixels = std::int64_t(camera.width) * camera.height;
    stats.covered = all.covered;
    stats.counters.add("intermediate_ms", p.intermediate_ms);
    stats.counters.add("warp_ms", std::chrono::duration<double, std::milli>(done - middle).count());
    stats.counters.add("intermediate_texels", double(p.intermediate_texels));
    stats.counters.add("blocks", double(p.tiles + blocks.finished));
    stats.counters.add("simd_vectors", double(all.vectors));
    stats.counters.add("windowed_vectors", double(all.windowed));
    stats.milliseconds = std::chrono::duration<double, std::milli>(done - p.start).count();
    return stats;
}

FrameStats SwRenderer::render(const Camera& camera, Image& out) {
    Phases p = reconstruct(camera, nullptr);
    return warp(camera, p, out);
}

std::vector<SumImage> SwRenderer::render_sums(const Camera& camera, FrameStats& stats) {
    if (camera.has_lens()) fail("sw: partial sums (distributed rendering) have no lens yet: render in one process");
    std::vector<SumImage> sums;
    const Phases p = reconstruct(camera, &sums);
    const detail::FetchCounts all = detail::FetchCounts::sum(p.fetches);
    stats = {};
    stats.pixels = std::int64_t(camera.width) * camera.height;
    stats.counters.add("intermediate_ms", p.intermediate_ms);
    stats.counters.add("intermediate_texels", double(p.intermediate_texels));
    stats.counters.add("simd_vectors", double(all.vectors));
    stats.counters.add("windowed_vectors", double(all.windowed));
    stats.milliseconds = p.intermediate_ms;
    return sums;
}

std::int64_t SwRenderer::finish_sums(const Camera& camera, std::vector<Image>& resolved, std::int64_t, Image& out) {
    // The frame set-up again (no reconstruction): the same camera gives the same intermediate grids.
    using clock = std::chrono::steady_clock;
    Phases p;
    p.start = clock::now();
    camera.validate("sw camera");
    if (m_options.depth == DepthSource::stored)
        fail("sw: partial sums (distributed rendering) have no depth correction yet: render in one process");
    p.frame = detail::make_sw_frame(m_light_field, camera, m_options.basis, pack_rgba(m_options.background), m_scale,
                                    m_contrasts);
    p.frame.rt.texel_windows = m_texel_windows;
    p.fetches.resize(std::size_t(m_pool.thread_count()));
    p.middle = p.start;
    if (resolved.size() != p.frame.slabs.size())
        fail("sw: finish_sums takes {} intermediates, got {}", p.frame.slabs.size(), resolved.size());
    m_shown = -1;
    for (std::size_t n = 0; n < p.frame.slabs.size(); ++n) {
        detail::SwSlabSetup& w = p.frame.slabs[n];
        if (w.width == 0) continue;
        if (resolved[n].width() != w.width || resolved[n].height() != w.height)
            fail("sw: intermediate {} is {}x{}, the frame's grid {}x{}", n, resolved[n].width(), resolved[n].height(),
                 w.width, w.height);
        m_intermediates[n] = std::move(resolved[n]);
        w.pixels = reinterpret_cast<std::uint32_t*>(m_intermediates[n].data());
        if (m_shown < 0) m_shown = int(n);
    }
    return warp(camera, p, out).covered;
}

} // namespace lumigraph
