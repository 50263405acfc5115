// SPDX-License-Identifier: MIT
// The HCI benchmark's scores (analysis/disparity_scores.h) on hand-made maps, the centre node's disparity read back
// from depth maps, and `lumigraph depth --hci-truth` end to end on a small HCI folder of a plane at a known disparity.
#include "lumigraph/analysis/disparity_scores.h"
#include "lumigraph/io/import/light_field_import.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "support/cli_run.h"
#include "support/errors.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace lumigraph {
namespace {

FloatImage map_of(int w, int h, float value) {
    FloatImage m;
    m.width = w;
    m.height = h;
    m.values.assign(std::size_t(w) * h, value);
    return m;
}

float& at(FloatImage& m, int x, int y) {
    return m.values[std::size_t(y) * m.width + x];
}

TEST(DisparityScores, TheBorderIsIgnoredAndTheThresholdIsStrict) {
    FloatImage truth = map_of(40, 36, 0), estimate = map_of(40, 36, 0);
    for (int y = 0; y < 36; ++y)
        for (int x = 0; x < 40; ++x) at(truth, x, y) = at(estimate, x, y) = 0.25f * float(x % 7) - 0.5f;
    at(estimate, 20, 18) += 0.5f;                  // bad
    at(estimate, 21, 18) += 0.0625f;               // within 0.07: good, but in the MSE
    at(estimate, 22, 18) = NAN;                    // no estimate: bad, left out of the MSE
    at(truth, 23, 18) = NAN;                       // no truth: not scored
    at(estimate, 3, 3) = at(estimate, 38, 34) = 9; // in the 15-pixel border
    const DisparityScores s = score_disparity(estimate, truth);
    EXPECT_EQ(s.pixels, std::size_t(10 * 6 - 1));
    EXPECT_EQ(s.unknown, 1u);
    EXPECT_DOUBLE_EQ(s.badpix_percent, 100.0 * 2 / 59);
    EXPECT_DOUBLE_EQ(s.mse_x100, 100 * (0.25 + 0.0625 * 0.0625) / 58);

    const DisparityScores exact = score_disparity(truth, truth, 0);
    EXPECT_EQ(exact.pixels, std::size_t(40 * 36 - 1));
    EXPECT_EQ(exact.mse_x100, 0);
    EXPECT_EQ(exact.badpix_percent, 0);
    test::expect_error_naming("estimate is 40x35, its ground truth 40x36",
                              [&] { score_disparity(map_of(40, 35, 0), truth); });
    test::expect_error_naming("a border of 18 pixels", [&] { score_disparity(truth, truth, 18); });
}

HciParameters small_rig() {
    HciParameters p;
    p.focal_length_mm = 100;
    p.sensor_size_mm = 35;
    p.resolution_x = 64;
    p.resolution_y = 56;
    p.cams_x = p.cams_y = 3;
    p.baseline_mm = 240; // 8x the benchmark's: the same disparities as its 512-pixel views
    p.focus_distance_m = 8.3;
    return p;
}

TEST(DisparityScores, TheCentreNodesDepthComesBackAsTheBenchmarksDisparity) {
    const HciParameters p = small_rig();
    SlabGeometry g = benchmark_slab_geometry(3, 3, 64, 56);
    g.st_z = p.focus_distance_m;
    Slab slab = Slab::allocate(g);
    auto depth = std::make_shared<std::vector<float>>(g.sample_count());
    // Node n's samples at disparity -1.5 + 0.2 n + 0.001 x: the centre node (n = 4) is told apart from the others.
    for (std::size_t n = 0; n < depth->size(); ++n) {
        const std::size_t node = n / g.node_pixels(), x = n % std::size_t(g.nu);
        (*depth)[n] = float(hci_z_of_disparity(p, -1.5 + 0.2 * double(node) + 0.001 * double(x)));
    }
    (*depth)[4 * g.node_pixels() + 5] = NAN;
    slab.set_depth(depth, DepthOrigin::unknown, "test");
    const FloatImage d = hci_centre_disparity(slab, p, "test");
    ASSERT_EQ(d.width, 64);
    ASSERT_EQ(d.height, 56);
    EXPECT_TRUE(std::isnan(d.at(5, 0)));
    for (int y = 0; y < 56; y += 11)
        for (int x = 6; x < 64; x += 7) EXPECT_NEAR(d.at(x, y), -0.7 + 0.001 * x, 1e-5) << x << "," << y;

    test::expect_error_naming("f.h5: has no depth maps", [&] { hci_centre_disparity(Slab::allocate(g), p, "f.h5"); });
    HciParameters wide = p;
    wide.cams_x = 5;
    test::expect_error_naming("describe 5x3 cameras", [&] { check_hci_slab(g, wide, "f.h5"); });
    SlabGeometry even = g;
    even.ns = even.nt = 4;
    HciParameters four = p;
    four.cams_x = four.cams_y = 4;
    test::expect_error_naming("f.h5: a 4x4 camera grid has no centre camera",
                              [&] { check_hci_slab(even, four, "f.h5"); });
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// A greyscale little-endian PFM of `value` everywhere.
void write_constant_pfm(const std::string& path, int w, int h, float value) {
    std::string bytes = "Pf\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n";
    for (int n = 0; n < w * h; ++n) bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
    write_text(path, bytes);
}

TEST(DisparityScores, DepthCommandScoresAPlaneAtAKnownDisparity) {
    LUMIGRAPH_REQUIRE_CLI();
    namespace fs = std::filesystem;
    test::TempFolder dir;
    const HciParameters p = small_rig();
    const std::string rig = dir.file("rig");
    fs::create_directories(rig);
    write_text(rig + "/parameters.cfg",
               "[intrinsics]\nfocal_length_mm = 100\nimage_resolution_x_px = 64\nimage_resolution_y_px = 56\n"
               "sensor_size_mm = 35\n[extrinsics]\nnum_cams_x = 3\nnum_cams_y = 3\nbaseline_mm = 240\n"
               "focus_distance_m = 8.3\n");
    // The importer's own geometry (from grey placeholders), then every view ray-traced of a textured plane at
    // disparity -0.8 (behind the focus plane) through that geometry.
    for (int n = 0; n < 9; ++n) write_png(rig + "/input_Cam00" + std::to_string(n) + ".png", Image(64, 56));
    WorkerPool pool(2);
    const SlabGeometry g = import_light_field(rig, {}, pool).light_field.slab(0).geometry();
    const double disparity = -0.8, z = hci_z_of_disparity(p, disparity);
    Scene scene;
    Texture t;
    t.kind = Texture::Kind::waves;
    t.colour_a = {0.5, 0.45, 0.5};
    t.colour_b = {0.3, -0.25, 0.2};
    t.frequency = {1.3, 0.9, 0}; // periods of 14 and 21 pixels: no alias within the sweep's 4 pixels
    scene.add_rectangle(-20, 20, -20, 20, z, t);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            Image view(64, 56);
            synthesize_node_image(scene, g, col, 2 - row, view.data());
            write_png(rig + "/input_Cam00" + std::to_string(3 * row + col) + ".png", view);
        }
    write_constant_pfm(rig + "/gt_disp_lowres.pfm", 64, 56, float(disparity));

    const std::string lf = dir.file("rig.h5"), out = dir.file("depth.h5");
    test::CliResult r = test::run_cli("import '" + rig + "' --format hci -o '" + lf + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = test::run_cli("depth '" + lf + "' -o '" + out + "' --hci-truth '" + rig + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::size_t line = r.output.find("centre view (node 1,1) against " + rig + "/gt_disp_lowres.pfm");
    ASSERT_NE(line, std::string::npos) << r.output;
    double mse = -1, badpix = -1;
    ASSERT_EQ(std::sscanf(r.output.c_str() + r.output.find("MSE x100 ", line), "MSE x100 %lf, BadPix(0.07) %lf", &mse,
                          &badpix),
              2)
        << r.output;
    std::printf("plane at disparity %.2f: MSE x100 %.4f, BadPix(0.07) %.2f %%\n", disparity, mse, badpix);
    EXPECT_LT(mse, 0.1) << r.output; // rms under 0.03 px (0.008 measured); the opposite sign would give 256
    EXPECT_LT(badpix, 2.0) << r.output;

    // A truncated ground truth is refused before the sweep, naming the file; nothing is written.
    write_text(rig + "/gt_disp_lowres.pfm", "Pf\n64 56\n-1.0\n1234");
    fs::remove(out);
    r = test::run_cli("depth '" + lf + "' -o '" + out + "' --hci-truth '" + rig + "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find(rig + "/gt_disp_lowres.pfm"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace lumigraph
