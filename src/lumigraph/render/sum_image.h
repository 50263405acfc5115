// SPDX-License-Identifier: MIT
// Images of fixed-point sums over ST nodes: the sums of disjoint node sets (gl's pipes, distributed ranks) add exactly.
#pragma once

#include "lumigraph/core/image.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumigraph {

/// The fixed-point form of a SumImage. Every word is a non-negative integer sum; a sum over all nodes is the sum of
/// the sums over any partition of them, in any order, so the resolved image does not depend on the partition.
enum class SumForm {
    /// rt and sw (texel_sums-inl.h): planes R|B and G|A, two 16-bit sums per word at 1/128 level per unit; rt's also
    /// carry the coverage (SumImage::coverage), sw's intermediates none (every texel covered).
    q15,
    /// gl: planes R, G, B, A (levels) and the basis weight, each in units of 2^-12 (gl_fixed_point_scale); a pixel is
    /// covered where its weight exceeds one half (the weights of a covered pixel sum to one).
    q12,
};

/// Units per level (colours) or per unit weight of the q12 form; gl's pipes write multiples of its inverse.
inline constexpr float gl_fixed_point_scale = 4096.0f;

/// A width x height image of sums. Row y is words [y * row_words(), (y + 1) * row_words()): its planes one after the
/// other, width words each, so that a band of rows is one contiguous range (the unit of distributed compositing).
struct SumImage {
    SumForm form = SumForm::q15;
    int planes = 0;
    int width = 0, height = 0;
    Rgba8 background{0, 0, 0, 0}; ///< what uncovered pixels resolve to
    std::vector<std::uint32_t> words;
    /// q15 from rt: one byte a pixel (row by row), non-zero where some slab covers it. The slab rule's, geometry alone,
    /// so every share of a frame has the same one: it is never summed. Empty: every pixel covered (or q12's weights).
    std::vector<std::uint8_t> coverage;

    /// A zeroed image (and a zeroed coverage plane, where `with_coverage`).
    static SumImage zeros(SumForm form, int planes, int width, int height, Rgba8 background,
                          bool with_coverage = false);
    std::size_t row_words() const { return std::size_t(planes) * std::size_t(width); }
    std::uint32_t* row(int y) { return words.data() + std::size_t(y) * row_words(); }
    const std::uint32_t* row(int y) const { return words.data() + std::size_t(y) * row_words(); }
};

/// gl's resolve of one pixel from its colour sums c (levels) and weight sum: the sum rounded to nearest (saturated at
/// 255) where covered, else the background. Exact sums, so pipes and ranks agree bit for bit.
inline Rgba8 resolve_gl_pixel(const float c[4], float weight, Rgba8 background, bool& covered) {
    covered = weight > 0.5f;
    if (!covered) return background;
    auto to8 = [](float v) { return std::uint8_t(int(v + 0.5f < 255.0f ? v + 0.5f : 255.0f)); };
    return Rgba8{to8(c[0]), to8(c[1]), to8(c[2]), to8(c[3])};
}

/// Resolves `rows` rows of sums laid out as `layout`'s rows (form, planes, width, background), starting at `sums`,
/// with those rows' coverage bytes (nullptr: every pixel covered; q15 only), into RGBA8 pixels `out` (width per row).
/// Returns the covered pixels.
std::int64_t resolve_sum_rows(const SumImage& layout, const std::uint32_t* sums, const std::uint8_t* coverage, int rows,
                              Rgba8* out);

/// The whole image resolved into `out` (resized). Returns the covered pixels.
std::int64_t resolve_sums(const SumImage& sums, Image& out);

/// into[n] += from[n] for n < count (each 16-bit half of a q15 word stays below 2^16: no carries cross halves).
void add_sum_words(const std::uint32_t* from, std::uint32_t* into, std::size_t count);

} // namespace lumigraph
