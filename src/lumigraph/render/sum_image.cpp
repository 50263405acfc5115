// SPDX-License-Identifier: MIT
// Images of fixed-point sums: resolving them to RGBA8 as the single-process methods do.
#include "lumigraph/render/sum_image.h"

#include "lumigraph/core/error.h"
#include "lumigraph/render/cpu/rt_frame.h"

#include <cstring>

namespace lumigraph {

SumImage SumImage::zeros(SumForm form, int planes, int width, int height, Rgba8 background, bool with_coverage) {
    SumImage s;
    s.form = form;
    s.planes = planes;
    s.width = width;
    s.height = height;
    s.background = background;
    s.words.assign(s.row_words() * std::size_t(height), 0u);
    if (with_coverage) s.coverage.assign(std::size_t(width) * std::size_t(height), 0);
    return s;
}

std::int64_t resolve_sum_rows(const SumImage& layout, const std::uint32_t* sums, const std::uint8_t* coverage_rows,
                              int rows, Rgba8* out) {
    const std::size_t w = std::size_t(layout.width), row_words = layout.row_words();
    std::int64_t covered = 0;
    for (int y = 0; y < rows; ++y) {
        const std::uint32_t* row = sums + std::size_t(y) * row_words;
        Rgba8* dst = out + std::size_t(y) * w;
        if (layout.form == SumForm::q15) {
            // The kernels' own packing, so that the bits are theirs.
            static_assert(sizeof(Rgba8) == sizeof(std::uint32_t));
            detail::pack_q15_sums(row, row + w, layout.width, reinterpret_cast<std::uint32_t*>(dst));
            if (!coverage_rows) {
                covered += std::int64_t(w);
                continue;
            }
            const std::uint8_t* coverage = coverage_rows + std::size_t(y) * w;
            for (std::size_t x = 0; x < w; ++x) {
                if (coverage[x])
                    ++covered;
                else
                    dst[x] = layout.background;
            }
        } else {
            for (std::size_t x = 0; x < w; ++x) {
                float c[4];
                for (std::size_t k = 0; k < 4; ++k) c[k] = float(row[k * w + x]) / gl_fixed_point_scale;
                bool is_covered = false;
                dst[x] =
                    resolve_gl_pixel(c, float(row[4 * w + x]) / gl_fixed_point_scale, layout.background, is_covered);
                covered += is_covered;
            }
        }
    }
    return covered;
}

std::int64_t resolve_sums(const SumImage& sums, Image& out) {
    if (out.width() != sums.width || out.height() != sums.height) out = Image(sums.width, sums.height);
    if (sums.height == 0 || sums.width == 0) return 0;
    return resolve_sum_rows(sums, sums.words.data(), sums.coverage.empty() ? nullptr : sums.coverage.data(),
                            sums.height, out.row(0));
}

void add_sum_words(const std::uint32_t* from, std::uint32_t* into, std::size_t count) {
    for (std::size_t n = 0; n < count; ++n) into[n] += from[n];
}

} // namespace lumigraph
