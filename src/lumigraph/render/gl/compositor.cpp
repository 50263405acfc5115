// SPDX-License-Identifier: MIT
// Software compositing of the pipes' partial images.
#include "lumigraph/render/gl/compositor.h"

#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/sum_image.h"

#include <algorithm>
#include <cstdint>

namespace lumigraph::detail {

std::int64_t composite_partials(const std::vector<PartialImage>& partials, Rgba8 background, WorkerPool& pool,
                                Image& out) {
    const int width = partials.at(0).width, height = partials.at(0).height;
    if (out.width() != width || out.height() != height) out = Image(width, height);
    const int workers = pool.thread_count();
    std::vector<std::int64_t> covered(std::size_t(workers), 0);
    pool.run([&](int worker) {
        const int y0 = height * worker / workers, y1 = height * (worker + 1) / workers;
        std::vector<float> sum(std::size_t(width) * 5);
        for (int y = y0; y < y1; ++y) {
            if (partials.size() == 1) {
                // One pipe: its sums are the totals (0 + x is x), resolved where they lie.
                const PartialImage& p = partials[0];
                const float* color = p.color + std::size_t(y) * width * 4;
                const float* weight = p.weight ? p.weight + std::size_t(y) * width : nullptr;
                Rgba8* row = out.row(y);
                for (std::size_t x = 0; x < std::size_t(width); ++x) {
                    const float* c = color + x * 4;
                    const float rgba[4] = {c[0], c[1], c[2], weight ? c[3] : 255.0f};
                    bool is_covered = false;
                    row[x] = resolve_gl_pixel(rgba, weight ? weight[x] : c[3], background, is_covered);
                    covered[std::size_t(worker)] += is_covered;
                }
                continue;
            }
            std::fill(sum.begin(), sum.end(), 0.0f);
            for (const PartialImage& p : partials) {
                const float* color = p.color + std::size_t(y) * width * 4;
                if (!p.weight) {
                    // The weight in alpha: every sample is opaque, so a covered pixel's alpha is 255 (set below).
                    for (std::size_t x = 0; x < std::size_t(width); ++x) {
                        for (std::size_t k = 0; k < 3; ++k) sum[x * 4 + k] += color[x * 4 + k];
                        sum[std::size_t(width) * 4 + x] += color[x * 4 + 3];
                    }
                    continue;
                }
                const float* weight = p.weight + std::size_t(y) * width;
                for (int x = 0; x < width * 4; ++x) sum[std::size_t(x)] += color[x];
                for (int x = 0; x < width; ++x) sum[std::size_t(width) * 4 + x] += weight[x];
            }
            if (!partials[0].weight)
                for (std::size_t x = 0; x < std::size_t(width); ++x) sum[x * 4 + 3] = 255.0f;
            Rgba8* row = out.row(y);
            for (int x = 0; x < width; ++x) {
                bool is_covered = false;
                row[x] =
                    resolve_gl_pixel(&sum[std::size_t(x) * 4], sum[std::size_t(width) * 4 + x], background, is_covered);
                covered[std::size_t(worker)] += is_covered;
            }
        }
    });
    std::int64_t all = 0;
    for (const std::int64_t c : covered) all += c;
    return all;
}

std::int64_t composite_depth_partials(const std::vector<PartialImage>& partials, const DepthFilm& film,
                                      Rgba8 background, WorkerPool& pool, Image& out) {
    const int width = film.width, height = film.height;
    if (out.width() != width || out.height() != height) out = Image(width, height);
    const int workers = pool.thread_count();
    pool.run([&](int worker) {
        const int y0 = height * worker / workers, y1 = height * (worker + 1) / workers;
        for (int y = y0; y < y1; ++y) {
            Rgba8* row = out.row(y);
            for (int x = 0; x < width; ++x) {
                const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
                const float* depth = &film.depth[p * 4];
                if (depth[3] < 0) {
                    row[x] = background;
                    continue;
                }
                // Exact sums of multiples of 2^-12, so in any pipe order; then surface_at's division per surface.
                float back[5] = {}, front[5] = {};
                for (const PartialImage& part : partials) {
                    for (std::size_t k = 0; k < 4; ++k) {
                        back[k] += part.color[p * 4 + k];
                        front[k] += part.front_color[p * 4 + k];
                    }
                    back[4] += part.weight[p];
                    front[4] += part.front_weight[p];
                }
                Color4 c{};
                for (std::size_t k = 0; k < 4; ++k) c[k] = back[4] > 0 ? 255.0 * back[k] / back[4] : 0.0;
                if (depth[2] > 0)
                    for (std::size_t k = 0; k < 4; ++k) {
                        const double f = front[4] > 0 ? 255.0 * front[k] / front[4] : 0.0;
                        c[k] += double(depth[2]) * (f - c[k]);
                    }
                row[x] = rounded_rgba8(c, background);
            }
        }
    });
    return film.covered;
}

} // namespace lumigraph::detail
