// SPDX-License-Identifier: MIT
// End to end: synthetic light fields reconstructed by rt against the ray-traced truth of the same scene.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"
#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace lumigraph;
using namespace lumigraph::test;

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
            // Alpha 0 is outside the slab; the plane itself reaches further.
            const CoveredDifference d = rgb_difference_where_covered(img, truth);
            EXPECT_GT(d.covered, c.width * c.height / 3) << basis_name(b);
            EXPECT_LE(d.worst, 1) << basis_name(b);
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
