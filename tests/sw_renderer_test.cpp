// SPDX-License-Identifier: MIT
// `sw` against `rt`: PSNR per basis and view, identical coverage, plane exactness, threads, slabs, the
// intermediate.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/sw_renderer.h"
#include "lumigraph/render/renderer_registry.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>
#include <utility>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

Image render(const char* method, const LightField& lf, Basis basis, const Camera& c, int threads, double scale = 1.0,
             bool windows = true, FrameStats* stats = nullptr) {
    WorkerPool pool(threads);
    RenderOptions o;
    o.basis = basis;
    if (std::string_view(method) == "sw") o.method.set("sw-scale", scale);
    o.method.set("windows", windows ? 1 : 0);
    const auto r = make_renderer(method, lf, o, pool);
    Image out;
    const FrameStats st = r->render(c, out);
    if (stats) *stats = st;
    return out;
}

std::vector<Camera> test_cameras() {
    return standard_views({97, 83}, {96, 72}, {80, 80}, {64, 64}, {80, 64}); // on axis: the paper's view, odd size
}

} // namespace

TEST(SwRenderer, MatchesRtForEveryBasisAndView) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(17, 17, 64, 64)});
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image rt = render("rt", lf, b, c, 2), sw = render("sw", lf, b, c, 2);
            EXPECT_GE(psnr(rt, sw), 40.0) << basis_name(b) << " " << c.width << "x" << c.height;
        }
}

TEST(SwRenderer, WindowsAndTheSeparableWarpAgreeWithGathersAndTheGeneralWarp) {
    // Reconstruction by windows gives the bits of gathers (rt_renderer_test); the separable warp blends rows,
    // then columns, so it rounds twice where the general warp rounds once: at most one level apart, same
    // coverage.
    const LightField lf = smooth_light_field({benchmark_slab_geometry(9, 7, 24, 20)});
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            FrameStats fast, slow;
            const Image a = render("sw", lf, b, c, 2, 1.0, true, &fast),
                        g = render("sw", lf, b, c, 2, 1.0, false, &slow);
            EXPECT_EQ(coverage_mismatches(a, g), 0) << basis_name(b);
            EXPECT_LE(max_channel_difference(a, g), 1) << basis_name(b);
            EXPECT_EQ(slow.counters.get("windowed_vectors"), 0);
            EXPECT_EQ(fast.covered, slow.covered);
            // The paper's view fetches by windows, which need 4 lanes or more: none on the one-lane SCALAR target.
            if (c.width == 97 && b != Basis::linear && std::string(detail::sw_simd_target()) != "SCALAR") {
                EXPECT_GT(fast.counters.get("windowed_vectors"), fast.counters.get("simd_vectors") * 3 / 4)
                    << basis_name(b);
            }
        }
}

/// Film `c` warped by sw's kernels from intermediates reconstructed in the renderer's tiles within the rows' spans
/// (the rest: the background, here a colour no texel has), or (`whole`) everywhere; `warp_windows` false: the general
/// warp everywhere, by gathers (the intermediate is the same either way).
std::vector<std::uint32_t> warp_of(const LightField& lf, const Camera& c, Basis b, bool whole, bool warp_windows = true,
                                   detail::FetchCounts* warp_counts = nullptr) {
    detail::SwFrame f = detail::make_sw_frame(lf, c, b, 0x01020304u, 1.0);
    std::vector<std::vector<std::uint32_t>> texels(f.slabs.size());
    for (std::size_t n = 0; n < f.slabs.size(); ++n) {
        detail::SwSlabSetup& w = f.slabs[n];
        if (w.width == 0) continue;
        if (whole) w.row_begin.clear(), w.row_end.clear();
        texels[n].assign(std::size_t(w.width) * std::size_t(w.height), 0x01020304u);
        w.pixels = texels[n].data();
        for (int y0 = 0; y0 < w.height; y0 += SwRenderer::tile_height)
            for (int x0 = 0; x0 < w.width; x0 += SwRenderer::tile_width)
                detail::sw_reconstruct_block(f, int(n), x0, std::min(x0 + SwRenderer::tile_width, w.width), y0,
                                             std::min(y0 + SwRenderer::tile_height, w.height));
    }
    f.rt.texel_windows = warp_windows;
    std::vector<std::uint32_t> out(std::size_t(c.width) * std::size_t(c.height));
    for (int y0 = 0; y0 < c.height; y0 += detail::sw_film_block_height)
        for (int x0 = 0; x0 < c.width; x0 += detail::sw_film_block_width) {
            const detail::FetchCounts n =
                detail::sw_warp_block(f, x0, std::min(x0 + detail::sw_film_block_width, c.width), y0,
                                      std::min(y0 + detail::sw_film_block_height, c.height), out.data());
            if (warp_counts) *warp_counts += n;
        }
    return out;
}

/// Views square to the slab planes rolled about the view axis (sw_frame.h: block_covered), one wider than the
/// slab.
std::vector<Camera> flat_rolled_views() {
    std::vector<Camera> v;
    for (const double degrees : {1.0, 30.0, 90.0, 200.0}) {
        const double a = degrees * M_PI / 180;
        v.push_back(Camera::look_at({0.1, -0.05, 3.0}, {0.1, -0.05, 0}, {std::sin(a), std::cos(a), 0}, 25, 150, 130));
    }
    v.push_back(Camera::look_at({0.3, 0.2, 2.5}, {0.3, 0.2, 0}, {1, 2, 0}, 70, 160, 120));
    return v;
}

/// flat_rolled_views, then views whose film is tilted to the slab planes (the square ones take the separable warp).
std::vector<Camera> covered_block_views() {
    std::vector<Camera> v = flat_rolled_views();
    for (const Camera& c : {off_axis_view({96, 72}), rolled_view({80, 80}), oblique_view({80, 64})}) v.push_back(c);
    v.push_back(Camera::look_at({0.1, 0.05, 0.8}, {0, 0, 0}, {0, 1, 0}, 60, 40, 36)); // eye between the planes
    return v;
}

TEST(SwRenderer, CoveredBlocksGiveTheGeneralWarpsBits) {
    // Blocks wholly covered skip the slab rule per pixel; the texels and weights stay those of the general warp.
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 5);
    for (Basis b : all_bases)
        for (const Camera& c : covered_block_views()) {
            EXPECT_EQ(warp_of(lf, c, b, false), warp_of(lf, c, b, false, false))
                << basis_name(b) << " " << c.width << "x" << c.height;
            FrameStats fast, general;
            render("sw", lf, b, c, 2, 1.0, true, &fast);
            render("sw", lf, b, c, 2, 1.0, false, &general);
            EXPECT_EQ(fast.covered, general.covered) << basis_name(b);
        }
}

TEST(SwRenderer, RolledBlocksWarpByTilesWithTheGeneralWarpsBits) {
    // Covered blocks of a rolled flat film warp by patches of 4 x Lanes / 4 pixels, each read from one tile of 4 or 8
    // intermediate rows where its footprint fits (the film at most a little coarser than the intermediate), else by
    // gathers: the general warp's bits either way. Tiles need 8 lanes or more (the AVX targets here); AVX2's tiles, 4
    // texels wide, hold a patch's footprint only where the film is finer than the intermediate. (Every target:
    // simd_targets_test.cpp.)
    const std::string target = detail::sw_simd_target();
    const int lanes = target.rfind("AVX3", 0) == 0 ? 16 : target == "AVX2" ? 8 : 4;
    const LightField coarse = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 9);
    const LightField fine = noise_light_field({benchmark_slab_geometry(5, 5, 192, 160)}, 10);
    for (Basis b : all_bases)
        for (const double degrees : {30.0, 135.0, 200.0, 301.0}) {
            const double a = degrees * M_PI / 180;
            auto view = [&](int width, int height) {
                return Camera::look_at({0.1, -0.05, 3.0}, {0.1, -0.05, 0}, {std::sin(a), std::cos(a), 0}, 25, width,
                                       height);
            };
            // The coarse intermediate magnified (4-row tiles), the fine one at about the film's pitch (8-row tiles
            // for most patches), then at a fifth of it (a patch spans more than 8 of its rows: gathers).
            for (const auto& [lf, c, tiled] :
                 {std::tuple{&coarse, view(302, 261), lanes >= 8}, std::tuple{&fine, view(242, 239), lanes >= 8},
                  std::tuple{&fine, view(102, 101), lanes == 16}, std::tuple{&fine, view(42, 38), false}}) {
                detail::FetchCounts counts;
                EXPECT_EQ(warp_of(*lf, c, b, false, true, &counts), warp_of(*lf, c, b, false, false))
                    << basis_name(b) << " " << degrees << " " << c.width;
                if (b == Basis::constant) continue; // (the constant basis's pieces take the general warp)
                if (tiled) {
                    EXPECT_GT(counts.windowed, counts.vectors * 9 / 10) << basis_name(b) << " " << c.width;
                } else if (c.width == 42 && lanes >= 8) {
                    EXPECT_EQ(counts.windowed, 0) << basis_name(b) << " " << c.width;
                }
            }
        }
}

TEST(SwRenderer, ABlockCountsAsCoveredOnlyWhereRtCoversEveryPixel) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 6);
    int covered_blocks = 0, partly = 0;
    for (const Camera& c : covered_block_views()) {
        const Image rt = render("rt", lf, Basis::bilinear, c, 1);
        const detail::SwFrame f = detail::make_sw_frame(lf, c, Basis::bilinear, 0, 1.0);
        const int before = covered_blocks;
        for (const auto& [bw, bh] : {std::pair{64, 16}, std::pair{7, 5}})
            for (int y0 = 0; y0 < c.height; y0 += bh)
                for (int x0 = 0; x0 < c.width; x0 += bw) {
                    const int x1 = std::min(x0 + bw, c.width), y1 = std::min(y0 + bh, c.height);
                    int covered = 0;
                    for (int y = y0; y < y1; ++y)
                        for (int x = x0; x < x1; ++x) covered += rt.at(x, y).a != 0;
                    if (!detail::block_covered(f, x0, x1, y0, y1)) {
                        partly += covered > 0 && covered < (x1 - x0) * (y1 - y0);
                        continue;
                    }
                    ++covered_blocks;
                    ASSERT_EQ(covered, (x1 - x0) * (y1 - y0)) << "block at " << x0 << ", " << y0;
                }
        EXPECT_GT(covered_blocks, before)
            << "a view whose blocks the covered path never takes, " << c.width << "x" << c.height;
    }
    EXPECT_GT(covered_blocks, 100);
    EXPECT_GT(partly, 10); // blocks across a coverage edge, left to the per-pixel rule
    // A constant basis's pieces take the general warp; the middle of a tilted, rolled view is covered.
    EXPECT_FALSE(detail::block_covered(detail::make_sw_frame(lf, flat_rolled_views()[1], Basis::constant, 0, 1.0), 70,
                                       80, 60, 70));
    EXPECT_TRUE(detail::block_covered(detail::make_sw_frame(lf, rolled_view({64, 64}), Basis::bilinear, 0, 1.0), 30, 34,
                                      30, 34));
    EXPECT_TRUE(detail::block_covered(detail::make_sw_frame(lf, flat_rolled_views()[1], Basis::bilinear, 0, 1.0), 70,
                                      80, 60, 70));
}

TEST(SwRenderer, TheIntermediateIsReconstructedOnlyWhereTheFilmsFootprintReaches) {
    // The film warped from the rows' spans gives the bits of the whole intermediate's warp.
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 7);
    std::vector<Camera> views = flat_rolled_views();
    for (const Camera& c : test_cameras()) views.push_back(c);
    views.push_back(Camera::look_at({0.1, 0.05, 0.8}, {0, 0, 0}, {0, 1, 0}, 60, 40, 36)); // eye between the planes
    for (Basis b : all_bases)
        for (const Camera& c : views) EXPECT_EQ(warp_of(lf, c, b, false), warp_of(lf, c, b, true)) << basis_name(b);
    const LightField box = noise_light_field(box_slab_geometries(6, 6, 5, 16, 12), 8);
    for (const Camera& c : box_views({40, 32}))
        EXPECT_EQ(warp_of(box, c, Basis::bilinear, false), warp_of(box, c, Basis::bilinear, true));
    // A roll of 30 degrees: the footprint, a square turned inside its bounding box, leaves about half of the grid.
    const detail::SwFrame rolled = detail::make_sw_frame(lf, flat_rolled_views()[1], Basis::bilinear, 0, 1.0);
    const detail::SwSlabSetup& w = rolled.slabs[0];
    EXPECT_LT(double(detail::reconstructed_texels(w)), 0.75 * w.width * w.height);
    EXPECT_GT(double(detail::reconstructed_texels(w)), 0.3 * w.width * w.height);
}

TEST(SwRenderer, CoversExactlyThePixelsRtCovers) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(9, 7, 24, 20)});
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras())
            for (double scale : {0.5, 1.0, 3.0}) {
                const Image rt = render("rt", lf, b, c, 2), sw = render("sw", lf, b, c, 2, scale);
                EXPECT_EQ(coverage_mismatches(rt, sw), 0) << basis_name(b) << " scale " << scale;
                for (int y = 0; y < c.height; ++y)
                    for (int x = 0; x < c.width; ++x) {
                        if (rt.at(x, y).a == 0) {
                            ASSERT_EQ(sw.at(x, y), rt.at(x, y));
                        }
                    }
            }
}

TEST(SwRenderer, PlaneOnTheUvPlaneReconstructsWithinTwoLevelsFromAnyView) {
    // Every node sees the same smooth texture f(u, v): any ray's colour is f at its UV point.
    const LightField lf = uv_plane_light_field(benchmark_slab_geometry(16, 16, 128, 128));
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const PlaneError e = uv_plane_error(render("sw", lf, b, c, 2), c);
            EXPECT_GT(e.checked, 0);
            EXPECT_LE(e.worst, 2) << basis_name(b);
        }
}

TEST(SwRenderer, OneThreadEqualsTwoThreadsBitForBit) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(8, 8, 32, 32)});
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image one = render("sw", lf, b, c, 1);
            EXPECT_EQ(one, render("sw", lf, b, c, 2)) << basis_name(b);
            EXPECT_EQ(one, render("sw", lf, b, c, 3)) << basis_name(b);
        }
}

TEST(SwRenderer, SeveralSlabsFollowTheSlabRuleOfRt) {
    const LightField lf = smooth_light_field(box_slab_geometries(6, 12, 12, 48, 48));
    for (Basis b : all_bases)
        for (const Camera& c : box_views({72, 64})) {
            const Image rt = render("rt", lf, b, c, 2), sw = render("sw", lf, b, c, 2);
            EXPECT_EQ(coverage_mismatches(rt, sw), 0) << basis_name(b);
            EXPECT_GE(psnr(rt, sw), 40.0) << basis_name(b);
        }
}

TEST(SwRenderer, ReconstructsOnlyTheContributingRegionAtTheResolutionRule) {
    // The paper's view: the frustum of the pixel centres is the UV extent less half a pixel (the film lies on the UV
    // plane), and the ST extent seen on the UV plane is wider.
    const SlabGeometry g = benchmark_slab_geometry(32, 32, 256, 256);
    std::vector<Slab> slabs;
    slabs.push_back(Slab::allocate(g));
    const LightField lf(std::move(slabs));
    const Camera c = benchmark_camera(512, 512);
    const detail::SwFrame f = detail::make_sw_frame(lf, c, Basis::bilinear, 0, 1.0);
    ASSERT_EQ(f.slabs.size(), 1u);
    const detail::SwSlabSetup& w = f.slabs[0];
    const double edge = 1 - 1.0 / 512;
    EXPECT_NEAR(w.region.x0, -edge, 1e-9);
    EXPECT_NEAR(w.region.x1, edge, 1e-9);
    EXPECT_NEAR(w.region.y0, -edge, 1e-9);
    EXPECT_NEAR(w.region.y1, edge, 1e-9);
    // No node contrast given: one texel per UV sample.
    EXPECT_NEAR(w.pitch_x, 2.0 / 256, 1e-12);
    EXPECT_NEAR(w.mu_b, 1.0, 1e-6);
    EXPECT_NEAR(w.width, 256 + 2 * detail::sw_margin_texels + 1, 2);
    // --sw-scale 2 doubles it; so does a node contrast whose product with the ST step per UV sample (31 / 256 / k
    // here, k = E.z / (E.z - 1)) exceeds the rule's budget of 2 levels but not 4.
    EXPECT_NEAR(detail::make_sw_frame(lf, c, Basis::bilinear, 0, 2.0).slabs[0].width,
                512 + 2 * detail::sw_margin_texels, 3);
    const double st_step = 31.0 / 256 * (c.eye.z - 1) / c.eye.z;
    EXPECT_NEAR(detail::make_sw_frame(lf, c, Basis::bilinear, 0, 1.0, {{3.0 / st_step}}).slabs[0].width,
                512 + 2 * detail::sw_margin_texels, 3);
    EXPECT_NEAR(detail::make_sw_frame(lf, c, Basis::bilinear, 0, 1.0, {{1.9 / st_step}}).slabs[0].width,
                256 + 2 * detail::sw_margin_texels + 1, 2);
    // Rolled by 45 degrees, 20 degree field of view: the corner rays reach +-tan(10 deg) E.z sqrt(2) on the
    // UV plane.
    const Camera rolled = Camera::look_at(c.eye, {0, 0, 0}, {1, 1, 0}, 20, 256, 256);
    const detail::SwFrame fr = detail::make_sw_frame(lf, rolled, Basis::bilinear, 0, 1.0);
    const double half = std::tan(10 * M_PI / 180) * c.eye.z * std::sqrt(2.0) * (1 - 1.0 / 256);
    EXPECT_NEAR(fr.slabs[0].region.x1, half, 1e-6);
    EXPECT_NEAR(fr.slabs[0].region.y0, -half, 1e-6);
}

TEST(SwRenderer, ThroughAFocalPlaneTheGridFollowsTheNodeImagesCurvature) {
    // Node images alike (node contrast 0): a ramp along u (curvature 0) and stripes one sample wide along u (second
    // differences of 510 levels along u, 0 along v).
    const SlabGeometry g = benchmark_slab_geometry(8, 8, 64, 64);
    auto light_field = [&](bool stripes) {
        Slab slab = Slab::allocate(g);
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i)
                for (int v = 0; v < g.nv; ++v)
                    for (int u = 0; u < g.nu; ++u) {
                        const auto level = std::uint8_t(stripes ? 255 * (u % 2) : 4 * u);
                        slab.mutable_node_image(i, k)[v * g.nu + u] = {level, level, level, 255};
                    }
        std::vector<Slab> slabs;
        slabs.push_back(std::move(slab));
        return LightField(std::move(slabs));
    };
    const LightField ramp = light_field(false), stripes = light_field(true);
    const SlabContrast flat = detail::slab_contrast(ramp.slab(0)), curved = detail::slab_contrast(stripes.slab(0));
    EXPECT_EQ(flat.nodes, 0);
    EXPECT_EQ(flat.uv_curvature, 0);
    EXPECT_EQ(curved.nodes, 0);
    // About as many u terms as v terms, half of them 510: the RMS lies near 510 / sqrt(2).
    EXPECT_NEAR(curved.uv_curvature, 510 / std::sqrt(2.0), 20);
    // An eye just beyond the ST plane: the ST step per UV sample is about 0, so only the curvature asks for texels.
    Camera near = Camera::look_at({0.1, 0.05, 1.02}, {0, 0, 0}, {0, 1, 0}, 60, 64, 64);
    const double plain_pitch = detail::make_sw_frame(stripes, near, Basis::bilinear, 0, 1.0, {curved}).slabs[0].pitch_x;
    EXPECT_NEAR(plain_pitch, g.uv.width() / g.nu, 1e-12) << "without a lens every lookup lies on a sample";
    near.focal_plane_z = -0.3;
    const detail::SwFrame off = detail::make_sw_frame(stripes, near, Basis::bilinear, 0, 1.0, {curved});
    EXPECT_NEAR(off.slabs[0].pitch_x, plain_pitch / detail::sw_max_texels_per_sample, 1e-12);
    const detail::SwFrame smooth = detail::make_sw_frame(ramp, near, Basis::bilinear, 0, 1.0, {flat});
    EXPECT_NEAR(smooth.slabs[0].pitch_x, plain_pitch, 1e-12) << "a ramp has no kinks to miss";
}

TEST(SwRenderer, ReportsTheIntermediateAndTheTimeSplit) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(8, 8, 32, 32)});
    WorkerPool pool(2);
    SwRenderer r(lf, {}, pool);
    EXPECT_EQ(r.layer("intermediate"), nullptr);
    Image out;
    const FrameStats s = r.render(benchmark_camera(64, 64), out);
    const Image* inter = r.layer("intermediate");
    ASSERT_NE(inter, nullptr);
    EXPECT_EQ(r.layer("sheared"), nullptr);
    const detail::SwFrame frame = detail::make_sw_frame(lf, benchmark_camera(64, 64), Basis::bilinear, 0, 1.0);
    EXPECT_EQ(s.counters.get("intermediate_texels"), double(detail::reconstructed_texels(frame.slabs[0])));
    EXPECT_LE(s.counters.get("intermediate_texels"), double(inter->width()) * inter->height());
    EXPECT_GT(s.counters.get("intermediate_ms"), 0);
    EXPECT_GT(s.counters.get("warp_ms"), 0);
    EXPECT_NEAR(s.milliseconds, s.counters.get("intermediate_ms") + s.counters.get("warp_ms"), 1e-6);
    EXPECT_EQ(s.covered, s.pixels); // the benchmark view: every pixel
    EXPECT_EQ(inter->at(inter->width() / 2, inter->height() / 2).a, 255);
    RenderOptions bad;
    bad.method.set("sw-scale", 100);
    EXPECT_ANY_THROW(SwRenderer(lf, bad, pool));
    RenderOptions foreign;
    foreign.method.set("pipes", 2);
    EXPECT_ANY_THROW(SwRenderer(lf, foreign, pool));
}
