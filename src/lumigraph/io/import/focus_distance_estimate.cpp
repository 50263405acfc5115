// SPDX-License-Identifier: MIT
// Focus distance from neighbouring views: a 1D search of the mean absolute difference per pair, then the median.
#include "lumigraph/io/import/focus_distance_estimate.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/median.h"
#include "lumigraph/parallel/guided_for.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph {
namespace {

// Grey (R + G + B) / 3 of an image, with the shift axis along the rows (transposed for along_y).
struct GreyPlane {
    int width = 0, height = 0; ///< along the shift axis, across it
    std::vector<float> grey;
    GreyPlane(const Image& image, bool along_y)
        : width(along_y ? image.height() : image.width()), height(along_y ? image.width() : image.height()),
          grey(std::size_t(width) * height) {
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const Rgba8 p = image.at(x, y);
                const std::size_t at = along_y ? std::size_t(x) * width + y : std::size_t(y) * width + x;
                grey[at] = (float(p.r) + float(p.g) + float(p.b)) / 3;
            }
    }
};

// Mean |a(x + delta/2) - b(x - delta/2)| over x in [margin, width - 1 - margin] on every `stride`-th line.
double shifted_difference(const GreyPlane& a, const GreyPlane& b, double delta, int margin, int stride) {
    const double ha = delta / 2, hb = -delta / 2;
    const int ia = int(std::floor(ha)), ib = int(std::floor(hb));
    const float fa = float(ha - ia), fb = float(hb - ib);
    double sum = 0;
    std::size_t n = 0;
    for (int y = 0; y < a.height; y += stride) {
        const float* ra = a.grey.data() + std::size_t(y) * a.width;
        const float* rb = b.grey.data() + std::size_t(y) * b.width;
        float line = 0;
        for (int x = margin; x <= a.width - 1 - margin; ++x) {
            // fraction 0 reads no further neighbour, so the window's last pixel stays inside
            const float va = fa > 0 ? (1 - fa) * ra[x + ia] + fa * ra[x + ia + 1] : ra[x + ia];
            const float vb = fb > 0 ? (1 - fb) * rb[x + ib] + fb * rb[x + ib + 1] : rb[x + ib];
            line += std::abs(va - vb);
        }
        sum += line;
        n += std::size_t(a.width - 2 * margin);
    }
    return n ? sum / double(n) : 0;
}

} // namespace

double neighbour_shift(const Image& a, const Image& b, bool along_y, int max_shift) {
    LUMIGRAPH_CHECK(a.width() == b.width() && a.height() == b.height() && max_shift >= 1);
    const GreyPlane pa(a, along_y), pb(b, along_y);
    const int margin = (max_shift + 1) / 2;
    LUMIGRAPH_CHECK(pa.width - 1 - 2 * margin >= 0);
    const int stride = std::max(1, int(std::size_t(pa.width) * pa.height / 65536));
    double best = 0, best_cost = std::numeric_limits<double>::infinity();
    const auto consider = [&](double delta) {
        if (delta < 0 || delta > max_shift) return;
        const double cost = shifted_difference(pa, pb, delta, margin, stride);
        if (cost < best_cost) best = delta, best_cost = cost;
    };
    for (int d = 0; d <= max_shift; ++d) consider(d);
    for (double step = 0.25; step >= 1.0 / 256; step /= 4) {
        const double centre = best;
        for (int k = -4; k <= 4; ++k)
            if (k != 0) consider(centre + k * step);
    }
    return best;
}

double estimate_focus_distance(const std::vector<NeighbourViews>& pairs, double tan_half_fov, WorkerPool& pool,
                               const std::string& description) {
    LUMIGRAPH_CHECK(!pairs.empty());
    const int width = pairs[0].a->width(), height = pairs[0].a->height();
    if (std::min(width, height) < 8)
        fail("{}: focus_distance: absent, and {}x{} images are too small to estimate it from: give focus_distance",
             description, width, height);
    const int max_shift = std::max(1, std::min(width, height) / 4);
    std::vector<double> shift(pairs.size());
    guided_for(pool, pairs.size(), [&](std::size_t p, int) {
        shift[p] = neighbour_shift(*pairs[p].a, *pairs[p].b, pairs[p].along_y, max_shift);
    });
    std::vector<double> per_baseline(pairs.size()), baselines(pairs.size());
    for (std::size_t p = 0; p < pairs.size(); ++p) {
        if (shift[p] >= max_shift) // the search's end: the true shift may lie beyond it
            fail("{}: focus_distance: absent, and neighbouring views shift by {} px or more (a quarter of the "
                 "image), too far to estimate it from: give focus_distance",
                 description, max_shift);
        per_baseline[p] = shift[p] / pairs[p].baseline;
        baselines[p] = pairs[p].baseline;
    }
    const double pixels_per_unit = median(per_baseline);
    const double median_shift = pixels_per_unit * median(baselines);
    if (!(median_shift >= 1.0 / 64))
        fail("{}: focus_distance: absent, and the views show no disparity to choose it from (median shift {:.4f} px "
             "between neighbouring views): give focus_distance",
             description, median_shift);
    return width / (2 * tan_half_fov) / pixels_per_unit;
}

} // namespace lumigraph
