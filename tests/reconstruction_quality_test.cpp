// SPDX-License-Identifier: MIT
// End to end: synthetic light fields reconstructed by rt against the ray-traced truth of the same scene.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace lumigraph;

namespace {


Image render(const LightField& lf, Basis basis, const Camera& camera, WorkerPool& pool) {
    RtRenderer r(lf, {basis, {}}, pool);
    Image out;
    r.render(camera, out);
    return out;
}

} // namespace

TEST(ReconstructionQuality, PlaneOnTheUvPlaneReconstructsItsTruthWithinOneLevelFromOffAxisViews) {
    WorkerPool pool(2);
    const auto scene = make_scene("plane");
    const LightField lf = synthesize_light_field(*scene, {benchmark_slab_geometry(8, 8, 256, 256)}, pool);
    const Camera cameras[] = {
        benchmark_camera(200, 160),
        Camera::look_at({0.5, -0.4, 2.6}, {0.1, 0.1, 0}, {0, 1, 0}, 30, 180, 150),
        Camera::look_at({-0.6, 0.3, 2.2}, {-0.2, 0, 0}, {0.3, 1, 0}, 40, 160, 160),
    };
    for (const Camera& c : cameras) {
        const Image truth = render_truth(*scene, c, pool);
        for (Basis b : all_bases) {
            const Image img = render(lf, b, c, pool);
            int worst = 0, covered = 0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const Rgba8 p = img.at(x, y), q = truth.at(x, y);
                    if (p.a == 0) continue; // outside the slab; the plane itself reaches further
                    ++covered;
                    worst = std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
                }
            EXPECT_GT(covered, c.width * c.height / 3) << basis_name(b);
            EXPECT_LE(worst, 1) << basis_name(b);
        }
    }
}

TEST(ReconstructionQuality, FruitAtThePapersSizeMatchesItsTruthAndDenserGridsDoBetter) {
    // The benchmark view at 256^2: one film pixel per UV sample, every pixel covered.
    WorkerPool pool(2);
    const auto scene = make_scene("fruit");
    const Camera view = benchmark_camera(256, 256);
    const Image truth = render_truth(*scene, view, pool);
    const LightField paper = synthesize_light_field(*scene, {benchmark_slab_geometry(32, 32, 256, 256)}, pool);
    const double psnr_32 = psnr(render(paper, Basis::bilinear, view, pool), truth);
    EXPECT_GE(psnr_32, 30.0);
    const LightField sparse = synthesize_light_field(*scene, {benchmark_slab_geometry(16, 16, 256, 256)}, pool);
    const double psnr_16 = psnr(render(sparse, Basis::bilinear, view, pool), truth);
    EXPECT_LT(psnr_16, psnr_32 - 1.0);
    std::printf("fruit bilinear PSNR: 16x16 nodes %.2f dB, 32x32 nodes %.2f dB\n", psnr_16, psnr_32);
}
