// SPDX-License-Identifier: MIT
// Comparing images in tests: largest channel difference, pixels off by more than a tolerance, PSNR
// (analysis/image_metrics), coverage masks and their mismatches.
#pragma once

#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/core/image.h"

#include <cstdint>
#include <vector>

namespace lumigraph::test {

/// Largest difference of two pixels over R, G, B and A.
int channel_difference(Rgba8 p, Rgba8 q);
/// Largest difference of two pixels over R, G and B.
int rgb_difference(Rgba8 p, Rgba8 q);

/// Largest channel_difference over all pixels of two images of the same size.
int max_channel_difference(const Image& a, const Image& b);

/// Pixels whose channel_difference exceeds `tolerance`.
int pixels_off_by_more_than(const Image& a, const Image& b, int tolerance);

/// Largest rgb_difference of `image` from `truth` over the pixels `image` covers (alpha > 0), and how many
/// those are.
struct CoveredDifference {
    int worst = 0;
    int covered = 0;
};
CoveredDifference rgb_difference_where_covered(const Image& image, const Image& truth);

/// Per pixel (row-major from the bottom row): true where the pixel differs from `background`.
std::vector<bool> coverage_mask(const Image& image, Rgba8 background);
/// Pixels that differ from `background`.
std::int64_t pixels_unlike(const Image& image, Rgba8 background);
/// Pixels with alpha > 0.
std::int64_t pixels_with_alpha(const Image& image);
/// Pixels covered (alpha > 0) in one image and not in the other.
int coverage_mismatches(const Image& a, const Image& b);

} // namespace lumigraph::test
