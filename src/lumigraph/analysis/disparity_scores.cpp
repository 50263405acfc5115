// SPDX-License-Identifier: MIT
#include "lumigraph/analysis/disparity_scores.h"

#include "lumigraph/core/error.h"

#include <cmath>

namespace lumigraph {

DisparityScores score_disparity(const FloatImage& estimate, const FloatImage& truth, int border, double threshold) {
    if (estimate.width != truth.width || estimate.height != truth.height)
        fail("disparity estimate is {}x{}, its ground truth {}x{}", estimate.width, estimate.height, truth.width,
             truth.height);
    if (border < 0 || 2 * border >= truth.width || 2 * border >= truth.height)
        fail("a border of {} pixels leaves nothing of a {}x{} disparity map to score", border, truth.width,
             truth.height);
    DisparityScores s;
    double squared = 0;
    std::size_t bad = 0, known = 0;
    for (int y = border; y < truth.height - border; ++y)
        for (int x = border; x < truth.width - border; ++x) {
            const double t = truth.at(x, y);
            if (!std::isfinite(t)) continue;
            ++s.pixels;
            const double e = estimate.at(x, y);
            if (!std::isfinite(e)) {
                ++s.unknown;
                ++bad;
                continue;
            }
            const double d = e - t;
            squared += d * d;
            ++known;
            if (std::abs(d) > threshold) ++bad;
        }
    s.mse_x100 = known ? 100 * squared / double(known) : 0;
    s.badpix_percent = s.pixels ? 100 * double(bad) / double(s.pixels) : 0;
    return s;
}

void check_hci_slab(const SlabGeometry& g, const HciParameters& p, const std::string& source) {
    if (g.ns != p.cams_x || g.nt != p.cams_y || g.nu != p.resolution_x || g.nv != p.resolution_y)
        fail("{}: a slab of {}x{} nodes of {}x{} samples, but the benchmark's parameters describe {}x{} cameras of "
             "{}x{} pixels",
             source, g.ns, g.nt, g.nu, g.nv, p.cams_x, p.cams_y, p.resolution_x, p.resolution_y);
    if (g.ns % 2 == 0 || g.nt % 2 == 0)
        fail("{}: a {}x{} camera grid has no centre camera, whose disparity the benchmark scores", source, g.ns, g.nt);
}

FloatImage hci_centre_disparity(const Slab& slab, const HciParameters& p, const std::string& source) {
    const SlabGeometry& g = slab.geometry();
    if (!slab.has_depth()) fail("{}: has no depth maps to score (run `lumigraph depth` first)", source);
    check_hci_slab(g, p, source);
    FloatImage out;
    out.width = g.nu;
    out.height = g.nv;
    out.values.resize(g.node_pixels());
    const float* z = slab.node_depth(g.ns / 2, g.nt / 2);
    for (std::size_t n = 0; n < out.values.size(); ++n)
        out.values[n] = std::isfinite(z[n]) ? float(hci_disparity_of_z(p, z[n])) : NAN;
    return out;
}

} // namespace lumigraph
