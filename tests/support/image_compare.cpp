// SPDX-License-Identifier: MIT
#include "image_compare.h"

#include <algorithm>
#include <cstdlib>

namespace lumigraph::test {

int rgb_difference(Rgba8 p, Rgba8 q) {
    return std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
}

int channel_difference(Rgba8 p, Rgba8 q) {
    return std::max(rgb_difference(p, q), std::abs(p.a - q.a));
}

int max_channel_difference(const Image& a, const Image& b) {
    int worst = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) worst = std::max(worst, channel_difference(a.at(x, y), b.at(x, y)));
    return worst;
}

int pixels_off_by_more_than(const Image& a, const Image& b, int tolerance) {
    int off = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) off += channel_difference(a.at(x, y), b.at(x, y)) > tolerance;
    return off;
}

CoveredDifference rgb_difference_where_covered(const Image& image, const Image& truth) {
    CoveredDifference d;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const Rgba8 p = image.at(x, y);
            if (p.a == 0) continue;
            ++d.covered;
            d.worst = std::max(d.worst, rgb_difference(p, truth.at(x, y)));
        }
    return d;
}

std::vector<bool> coverage_mask(const Image& image, Rgba8 background) {
    std::vector<bool> mask(std::size_t(image.width()) * image.height());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) mask[std::size_t(y) * image.width() + x] = image.at(x, y) != background;
    return mask;
}

std::int64_t pixels_unlike(const Image& image, Rgba8 background) {
    const std::vector<bool> mask = coverage_mask(image, background);
    return std::count(mask.begin(), mask.end(), true);
}

std::int64_t pixels_with_alpha(const Image& image) {
    std::int64_t n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += image.at(x, y).a != 0;
    return n;
}

int coverage_mismatches(const Image& a, const Image& b) {
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += (a.at(x, y).a == 0) != (b.at(x, y).a == 0);
    return n;
}

} // namespace lumigraph::test
