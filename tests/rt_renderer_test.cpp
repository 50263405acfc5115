// SPDX-License-Identifier: MIT
// `rt` against the naive per-ray oracle for every basis, slab layout and view; threads; analytic plane
// exactness.
#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

Image render_rt(const LightField& lf, Basis basis, const Camera& c, int threads, Rgba8 background = {}) {
    WorkerPool pool(threads);
    RtRenderer r(lf, {basis, background}, pool);
    Image out;
    r.render(c, out);
    return out;
}

std::vector<Camera> test_cameras() {
    return standard_views({67, 45}, {64, 48}, {50, 50}, {40, 40}, {48, 40}); // 67x45 on axis: odd size, SIMD tails
}

} // namespace

TEST(RtRenderer, MatchesTheNaiveOracleForEveryBasisAndView) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 1);
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image fast = render_rt(lf, b, c, 2, {1, 2, 3, 4});
            const Image ref = reconstruct_reference(lf, b, c, {1, 2, 3, 4});
            // Float set-up and weights against double: a lane near a cell edge may round the other way.
            const int off = pixels_off_by_more_than(fast, ref, 1);
            EXPECT_LE(off, c.width * c.height / 500) << basis_name(b) << " pixels off by more than 1";
        }
}

TEST(RtRenderer, SeveralSlabsFollowTheSlabRuleOfTheOracle) {
    const LightField lf = noise_light_field(box_slab_geometries(6, 6, 5, 16, 12), 2);
    for (Basis b : all_bases)
        for (const Camera& c : box_views({48, 40})) {
            const Image fast = render_rt(lf, b, c, 2);
            const Image ref = reconstruct_reference(lf, b, c);
            EXPECT_GT(pixels_unlike(ref, Rgba8{}), c.width * c.height / 10);
            EXPECT_LE(pixels_off_by_more_than(fast, ref, 1), c.width * c.height / 200) << basis_name(b);
        }
}

TEST(RtRenderer, OneThreadEqualsSeveralThreadsBitForBit) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(8, 8, 32, 32)}, 3);
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image one = render_rt(lf, b, c, 1);
            EXPECT_EQ(one, render_rt(lf, b, c, 2)) << basis_name(b);
            EXPECT_EQ(one, render_rt(lf, b, c, 5)) << basis_name(b);
        }
}

TEST(RtRenderer, SequenceOfFramesEqualsSingleRenders) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(8, 8, 32, 32)}, 4);
    WorkerPool pool(2);
    RtRenderer r(lf, {Basis::bilinear, {}}, pool);
    Image frame;
    for (const Camera& c : test_cameras()) {
        const FrameStats stats = r.render(c, frame);
        EXPECT_EQ(frame, render_rt(lf, Basis::bilinear, c, 1));
        EXPECT_EQ(stats.counters.get("blocks"), ((c.width + 63) / 64) * ((c.height + 15) / 16));
        EXPECT_EQ(stats.pixels, std::int64_t(c.width) * c.height);
        EXPECT_EQ(stats.covered, pixels_with_alpha(frame)); // noise alphas blend to 0 (almost) nowhere
    }
}

TEST(RtRenderer, PlaneOnTheUvPlaneReconstructsExactlyFromAnyView) {
    // Every node sees the same smooth texture f(u, v) on the UV plane, so the light field of that plane is
    // exact: any eye ray's colour is f at its UV point, which bilinear UV filtering reproduces up to
    // curvature.
    const LightField lf = uv_plane_light_field(benchmark_slab_geometry(16, 16, 128, 128));
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras())
            EXPECT_LE(uv_plane_error(render_rt(lf, b, c, 2), c).worst, 1) << basis_name(b);
}

TEST(RtRenderer, BenchmarkViewCoversEveryPixel) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(4, 4, 8, 8)}, 5);
    const Camera c = benchmark_camera(64, 64);
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
            ASSERT_TRUE(reconstruct_ray(lf, Basis::bilinear, c.eye, c.ray_direction(x + 0.5, y + 0.5)).has_value());
    EXPECT_LE(
        max_channel_difference(render_rt(lf, Basis::bilinear, c, 1), reconstruct_reference(lf, Basis::bilinear, c)), 1);
}

TEST(RtRenderer, WindowedFetchesGiveTheBitsOfGathers) {
    // Windows replace gathers only where every active lane's texels fit one; the integer sums make both paths
    // equal bit for bit, except cubic at the grid border, where a window sums the folded weights before
    // rounding.
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 6);
    std::vector<Camera> cams = test_cameras();
    cams.push_back(benchmark_camera(96, 80));
    cams.push_back(wide_view({40, 40})); // node images end inside vectors
    for (Basis b : all_bases)
        for (const Camera& c : cams) {
            detail::RtFrame f = detail::make_rt_frame(lf, c, b, 0);
            std::vector<std::uint32_t> windowed(std::size_t(c.width) * c.height), gathered(windowed.size());
            const std::int64_t used = detail::rt_render_block(f, 0, c.width, 0, c.height, windowed.data()).windowed;
            f.texel_windows = false;
            EXPECT_EQ(detail::rt_render_block(f, 0, c.width, 0, c.height, gathered.data()).windowed, 0);
            int worst = 0;
            for (std::size_t p = 0; p < windowed.size(); ++p)
                for (int ch = 0; ch < 4; ++ch)
                    worst = std::max(
                        worst, std::abs(int((windowed[p] >> (8 * ch)) & 0xFF) - int((gathered[p] >> (8 * ch)) & 0xFF)));
            EXPECT_LE(worst, b == Basis::cubic ? 1 : 0) << basis_name(b);
            if (b == Basis::constant || b == Basis::bilinear) {
                EXPECT_EQ(windowed, gathered) << basis_name(b);
            }
            // Most vectors of the benchmark view (windows need 4 lanes or more: none on SCALAR, which a
            // LUMIGRAPH_SIMD cap may force).
            if (b != Basis::linear && c.height == 80 && std::string(detail::rt_simd_target()) != "SCALAR") {
                EXPECT_GT(used, c.width * c.height / 16 / 2) << basis_name(b);
            }
        }
}

TEST(RtRenderer, RolledFlatFilmsRenderByTilesWithTheBitsOfGathers) {
    // A flat film rolled so that a row of lanes climbs across UV rows renders by patches of 4 x Lanes / 4 pixels,
    // each node read from one tile of 4 or 8 UV rows where the patch's footprint fits (node images at about the
    // film's pitch or coarser), else by gathers: the bits of gathers (cubic: within a level at the grid border, as
    // for windows). Tiles need 8 lanes or more (the AVX targets here); AVX2's tiles, 4 texels wide, hold a patch's
    // footprint only where the film is finer than the node images.
    const std::string target = detail::rt_simd_target();
    const int lanes = target.rfind("AVX3", 0) == 0 ? 16 : target == "AVX2" ? 8 : 4;
    const LightField lf = noise_light_field({benchmark_slab_geometry(5, 5, 192, 160)}, 11);
    for (Basis b : all_bases)
        for (const double degrees : {30.0, 135.0, 200.0, 301.0})
            for (const auto& [size, tiled] :
                 {std::pair{242, lanes >= 8}, std::pair{102, lanes == 16}, std::pair{42, false}}) {
                const double a = degrees * M_PI / 180;
                const Camera c = Camera::look_at({0.1, -0.05, 3.0}, {0.1, -0.05, 0}, {std::sin(a), std::cos(a), 0}, 25,
                                                 size, size - 3); // (a height no patch divides)
                detail::RtFrame f = detail::make_rt_frame(lf, c, b, 0);
                std::vector<std::uint32_t> patches(std::size_t(c.width) * c.height), gathered(patches.size());
                detail::FetchCounts n;
                for (int y0 = 0; y0 < c.height; y0 += 16) // (the renderer's blocks)
                    for (int x0 = 0; x0 < c.width; x0 += 64)
                        n += detail::rt_render_block(f, x0, std::min(x0 + 64, c.width), y0, std::min(y0 + 16, c.height),
                                                     patches.data());
                f.texel_windows = false;
                detail::rt_render_block(f, 0, c.width, 0, c.height, gathered.data());
                int worst = 0;
                for (std::size_t p = 0; p < patches.size(); ++p)
                    for (int ch = 0; ch < 4; ++ch)
                        worst = std::max(worst, std::abs(int((patches[p] >> (8 * ch)) & 0xFF) -
                                                         int((gathered[p] >> (8 * ch)) & 0xFF)));
                EXPECT_LE(worst, b == Basis::cubic ? 1 : 0) << basis_name(b) << " " << degrees << " " << size;
                if (b != Basis::cubic) EXPECT_EQ(patches, gathered) << basis_name(b) << " " << degrees << " " << size;
                if (b == Basis::linear) continue; // (the linear basis gathers)
                if (tiled)
                    EXPECT_GT(n.windowed, n.vectors * 9 / 10) << basis_name(b) << " " << degrees << " " << size;
                else if (size == 42 && lanes >= 8) // (too fine for any tile; narrow vectors' rows may still fit)
                    EXPECT_LT(n.windowed, n.vectors / 2) << basis_name(b) << " " << degrees << " " << size;
            }
}
