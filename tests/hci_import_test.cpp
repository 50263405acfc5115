// SPDX-License-Identifier: MIT
// The HCI import's geometry against the benchmark's ground-truth disparity: parallax between nodes as the slab
// predicts.
#include "lumigraph/io/import/hci_import.h"
#include "lumigraph/io/import/light_field_import.h"
#include "lumigraph/io/import/pfm_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

const fs::path hci = fs::path(LUMIGRAPH_SHARED_DATA) / "hci-backgammon-9x9";

double luminance(const Rgba8& p) {
    return 0.299 * p.r + 0.587 * p.g + 0.114 * p.b;
}

// Luminance of node (i, k) at continuous pixel position (x, y) (bilinear; pixel centres at integers).
double sample(const Slab& slab, int i, int k, double x, double y) {
    const SlabGeometry& g = slab.geometry();
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const Rgba8* img = slab.node_image(i, k);
    auto at = [&](int xx, int yy) { return luminance(img[std::size_t(yy) * g.nu + xx]); };
    return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
           fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

} // namespace

TEST(HciImport, DisparityZeroIsTheUvPlaneAndTheConversionRoundTrips) {
    HciParameters p;
    p.focal_length_mm = 100;
    p.sensor_size_mm = 35;
    p.resolution_x = p.resolution_y = 512;
    p.baseline_mm = 30;
    p.focus_distance_m = 8.3;
    EXPECT_DOUBLE_EQ(hci_z_of_disparity(p, 0), 0);
    EXPECT_DOUBLE_EQ(hci_disparity_of_z(p, 0), 0);
    for (double d : {-1.7, -0.5, 0.3, 0.7}) EXPECT_NEAR(hci_disparity_of_z(p, hci_z_of_disparity(p, d)), d, 1e-9);
    EXPECT_GT(hci_z_of_disparity(p, 0.7), 0);  // positive disparity: in front of the focus plane, nearer the cameras
    EXPECT_LT(hci_z_of_disparity(p, -1.7), 0); // negative: behind it
}

TEST(HciImport, ParallaxBetweenNodesMatchesTheGroundTruthDisparityThroughTheSlabGeometry) {
    if (!fs::is_directory(hci)) GTEST_SKIP() << hci << " is absent (see shared/data/README.md)";
    WorkerPool pool(2);
    const auto imported = import_light_field(hci.string(), {}, pool);
    const HciParameters p = read_hci_parameters((hci / "parameters.cfg").string());
    const FloatImage disparity = read_pfm((hci / "gt_disp_lowres.pfm").string()); // centre view, row 0 at the bottom
    const Slab& slab = imported.light_field.slab(0);
    const SlabGeometry& g = slab.geometry();
    ASSERT_EQ(disparity.width, g.nu);
    ASSERT_EQ(disparity.height, g.nv);
    const int c = 4, steps = 4, r = 6;
    const double pixel = g.uv.width() / g.nu, step_s = g.st.width() / (g.ns - 1);

    // Patches of nearly constant disparity: the measured shift to the node `steps` away along s, and along t, against
    // the shift the slab predicts for the point at height z: a ray from the node through it moves by
    // -z / (st_z - z) per unit of s on the UV plane.
    std::vector<double> errors;
    int positive_checked = 0, negative_checked = 0;
    for (int y = 24; y < g.nv - 24; y += 16)
        for (int x = 24; x < g.nu - 24; x += 16) {
            float lo = 1e9f, hi = -1e9f;
            double contrast = 0;
            for (int yy = -r; yy <= r; ++yy)
                for (int xx = -r; xx <= r; ++xx) {
                    lo = std::min(lo, disparity.at(x + xx, y + yy));
                    hi = std::max(hi, disparity.at(x + xx, y + yy));
                    contrast =
                        std::max(contrast, std::abs(sample(slab, c, c, x + xx, y + yy) - sample(slab, c, c, x, y)));
                }
            if (hi - lo > 0.05f || contrast < 20) continue;
            const double z = hci_z_of_disparity(p, disparity.at(x, y));
            const double predicted = -z / (g.st_z - z) * steps * step_s / pixel; // pixels
            for (int axis = 0; axis < 2; ++axis) {
                double best = 1e300, best_shift = 0;
                for (double shift = -12; shift <= 12; shift += 0.05) {
                    double e = 0;
                    for (int yy = -r; yy <= r; ++yy)
                        for (int xx = -r; xx <= r; ++xx) {
                            const double a = sample(slab, c, c, x + xx, y + yy);
                            const double b = axis == 0 ? sample(slab, c + steps, c, x + xx + shift, y + yy)
                                                       : sample(slab, c, c + steps, x + xx, y + yy + shift);
                            e += (a - b) * (a - b);
                        }
                    if (e < best) best = e, best_shift = shift;
                }
                errors.push_back(std::abs(best_shift - predicted));
                (disparity.at(x, y) > 0 ? positive_checked : negative_checked)++;
            }
        }
    ASSERT_GT(errors.size(), 100u);
    EXPECT_GE(positive_checked, 4); // few textured patches lie in front of the focus plane
    EXPECT_GT(negative_checked, 10);
    std::sort(errors.begin(), errors.end());
    const double median = errors[errors.size() / 2], p80 = errors[errors.size() * 8 / 10];
    std::printf("%zu patch shifts over %d nodes: median error %.3f px, 80th percentile %.3f px\n", errors.size(), steps,
                median, p80);
    EXPECT_LT(median, 0.2); // 4 node steps move the far background by 6 px: a sign error or wrong scale fails
    EXPECT_LT(p80, 0.5);
}
