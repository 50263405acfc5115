// SPDX-License-Identifier: MIT
// Software compositing of the pipes' partial images.
#include "lumigraph/render/gl/compositor.h"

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
            std::fill(sum.begin(), sum.end(), 0.0f);
            for (const PartialImage& p : partials) {
                const float* color = p.color + std::size_t(y) * width * 4;
                const float* weight = p.weight + std::size_t(y) * width;
                for (int x = 0; x < width * 4; ++x) sum[std::size_t(x)] += color[x];
                for (int x = 0; x < width; ++x) sum[std::size_t(width) * 4 + x] += weight[x];
            }
            Rgba8* row = out.row(y);
            auto to8 = [](float v) { return std::uint8_t(int(std::min(v + 0.5f, 255.0f))); };
            for (int x = 0; x < width; ++x) {
                const float* c = &sum[std::size_t(x) * 4];
                const bool is_covered = sum[std::size_t(width) * 4 + x] > 0.5f;
                row[x] = is_covered ? Rgba8{to8(c[0]), to8(c[1]), to8(c[2]), to8(c[3])} : background;
                covered[std::size_t(worker)] += is_covered;
            }
        }
    });
    std::int64_t all = 0;
    for (const std::int64_t c : covered) all += c;
    return all;
}

} // namespace lumigraph::detail
