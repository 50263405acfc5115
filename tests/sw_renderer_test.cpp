// SPDX-License-Identifier: MIT
// `sw` against `rt`: PSNR per basis and view, identical coverage, plane exactness, threads, slabs, the intermediate.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/sw_renderer.h"
#include "lumigraph/render/renderer_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace lumigraph;

namespace {


std::uint8_t to8(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))); }

/// Node images of low-frequency sines whose phase moves with the node (a smooth parallax), opaque.
LightField smooth_light_field(const std::vector<SlabGeometry>& geometries) {
    std::vector<Slab> slabs;
    for (const SlabGeometry& g : geometries) {
        Slab s = Slab::allocate(g);
        const double su = 2.0 / g.uv.width(), sv = 2.0 / g.uv.height();
        const double ss = 2.0 / g.st.width(), st = 2.0 / g.st.height();
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                const Vec3 n = g.node_position(i, k);
                Rgba8* img = s.mutable_node_image(i, k);
                for (int l = 0; l < g.nv; ++l)
                    for (int j = 0; j < g.nu; ++j) {
                        const Vec3 p = g.sample_position(j, l);
                        const double u = p.x * su, v = p.y * sv, a = n.x * ss, b = n.y * st;
                        auto f = [&](int ch) {
                            return 127.5 + 70 * std::sin(3.0 * u + 0.5 * a + ch) * std::cos(2.5 * v - 0.4 * b - 0.5 * ch) +
                                   40 * std::sin(1.7 * (u + v) + 0.3 * a * b + 2 * ch);
                        };
                        img[std::size_t(l) * g.nu + j] = {to8(f(0)), to8(f(1)), to8(f(2)), 255};
                    }
            }
        slabs.push_back(std::move(s));
    }
    return LightField(std::move(slabs));
}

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
    return {
        benchmark_camera(97, 83),                                                  // the paper's view, odd size
        Camera::look_at({0.4, -0.3, 2.6}, {0.1, 0.05, 0}, {0, 1, 0}, 40, 96, 72),  // off-axis
        Camera::look_at({-0.2, 0.3, 3.0}, {0, 0, 0}, {0.5, 1, 0}, 30, 80, 80),     // rolled up vector
        Camera::look_at({0.0, 0.0, 3.5}, {0, 0, 0}, {0, 1, 0}, 60, 64, 64),        // wider than the slab: borders
        Camera::look_at({1.6, 0.2, 2.2}, {0.0, 0.0, 0}, {0, 1, 0}, 45, 80, 64),    // oblique, partly uncovered
    };
}

/// Pixels covered by one image (alpha > 0) but not by the other.
int coverage_mismatches(const Image& a, const Image& b) {
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += (a.at(x, y).a == 0) != (b.at(x, y).a == 0);
    return n;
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
    // Reconstruction by windows gives the bits of gathers (rt_renderer_test); the separable warp blends rows, then
    // columns, so it rounds twice where the general warp rounds once: at most one level apart, same coverage.
    const LightField lf = smooth_light_field({benchmark_slab_geometry(9, 7, 24, 20)});
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            FrameStats fast, slow;
            const Image a = render("sw", lf, b, c, 2, 1.0, true, &fast), g = render("sw", lf, b, c, 2, 1.0, false, &slow);
            EXPECT_EQ(coverage_mismatches(a, g), 0) << basis_name(b);
            int worst = 0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const Rgba8 p = a.at(x, y), q = g.at(x, y);
                    worst = std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
                }
            EXPECT_LE(worst, 1) << basis_name(b);
            EXPECT_EQ(slow.counters.get("windowed_vectors"), 0);
            EXPECT_EQ(fast.covered, slow.covered);
            if (c.width == 97 && b != Basis::linear) { // the paper's view
                EXPECT_GT(fast.counters.get("windowed_vectors"), fast.counters.get("simd_vectors") * 3 / 4) << basis_name(b);
            }
        }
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
    const SlabGeometry g = benchmark_slab_geometry(16, 16, 128, 128);
    Slab s = Slab::allocate(g);
    auto f = [](double u, double v, int ch) { return 127.5 + 100 * std::sin(2.0 * u + ch) * std::cos(1.5 * v - ch); };
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            for (int l = 0; l < g.nv; ++l)
                for (int j = 0; j < g.nu; ++j) {
                    const Vec3 p = g.sample_position(j, l);
                    s.mutable_node_image(i, k)[l * g.nu + j] = {to8(f(p.x, p.y, 0)), to8(f(p.x, p.y, 1)),
                                                                to8(f(p.x, p.y, 2)), 255};
                }
    std::vector<Slab> slabs;
    slabs.push_back(std::move(s));
    const LightField lf(std::move(slabs));
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image img = render("sw", lf, b, c, 2);
            int worst = 0, checked = 0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const Rgba8 p = img.at(x, y);
                    if (p.a == 0) continue;
                    const Vec3 r = c.ray_direction(x + 0.5, y + 0.5);
                    const double lambda = -c.eye.z / r.z;
                    const double u = c.eye.x + lambda * r.x, v = c.eye.y + lambda * r.y;
                    if (std::abs(u) > 1 - 1.0 / 128 || std::abs(v) > 1 - 1.0 / 128) continue; // clamped edge half-texel
                    ++checked;
                    worst = std::max({worst, std::abs(p.r - int(std::lround(f(u, v, 0)))),
                                      std::abs(p.g - int(std::lround(f(u, v, 1)))),
                                      std::abs(p.b - int(std::lround(f(u, v, 2))))});
                }
            EXPECT_GT(checked, 0);
            EXPECT_LE(worst, 2) << basis_name(b);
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
    const std::vector<Camera> cams = {
        Camera::look_at({0.5, 0.3, 4.0}, {0, 0, -0.1}, {0, 1, 0}, 40, 72, 64),
        Camera::look_at({4.0, 0.3, 4.0}, {0, 0, -0.1}, {0, 0, 1}, 50, 72, 64),    // between +z and +x
        Camera::look_at({-3.6, -3.6, -3.6}, {0, 0, -0.1}, {0, 0, 1}, 50, 64, 64), // a corner: three faces
    };
    for (Basis b : all_bases)
        for (const Camera& c : cams) {
            const Image rt = render("rt", lf, b, c, 2), sw = render("sw", lf, b, c, 2);
            EXPECT_EQ(coverage_mismatches(rt, sw), 0) << basis_name(b);
            EXPECT_GE(psnr(rt, sw), 40.0) << basis_name(b);
        }
}

TEST(SwRenderer, ReconstructsOnlyTheContributingRegionAtTheResolutionRule) {
    // The paper's view: the frustum and the UV extent project to [-1/k, 1/k]^2 on the ST plane, k = E.z/(E.z - 1).
    const SlabGeometry g = benchmark_slab_geometry(32, 32, 256, 256);
    std::vector<Slab> slabs;
    slabs.push_back(Slab::allocate(g));
    const LightField lf(std::move(slabs));
    const Camera c = benchmark_camera(512, 512);
    const double k = c.eye.z / (c.eye.z - 1);
    const detail::SwFrame f = detail::make_sw_frame(lf, c, Basis::bilinear, 0, 1.0);
    ASSERT_EQ(f.slabs.size(), 1u);
    const detail::SwSlabSetup& w = f.slabs[0];
    // (The frustum is that of the pixel centres: half a pixel in from the film's edge.)
    const double edge = (1 - 1.0 / 512) / k;
    EXPECT_NEAR(w.region.x0, -edge, 1e-9);
    EXPECT_NEAR(w.region.x1, edge, 1e-9);
    EXPECT_NEAR(w.region.y0, -edge, 1e-9);
    EXPECT_NEAR(w.region.y1, edge, 1e-9);
    // Film pixels (2/512 on the UV plane) are finer than the UV samples (2/256): one texel per UV sample.
    EXPECT_NEAR(w.footprint, 2.0 / 512 / k, 1e-6);
    EXPECT_NEAR(w.pitch_x, 2.0 / 256 / k, 1e-12);
    EXPECT_NEAR(w.mu_b, 1.0, 1e-6);
    EXPECT_NEAR(w.width, 256 + 2 * detail::sw_margin_texels + 1, 2);
    // --sw-scale 2 doubles it; a rotated camera's region is the bounding box of its projected frustum.
    EXPECT_NEAR(detail::make_sw_frame(lf, c, Basis::bilinear, 0, 2.0).slabs[0].width, 512 + 2 * detail::sw_margin_texels, 3);
    // Rolled by 45 degrees, 20 degree field of view: the corner rays reach +-tan(10 deg) E.z sqrt(2) on the UV plane.
    const Camera rolled = Camera::look_at(c.eye, {0, 0, 0}, {1, 1, 0}, 20, 256, 256);
    const detail::SwFrame fr = detail::make_sw_frame(lf, rolled, Basis::bilinear, 0, 1.0);
    const double half = std::tan(10 * M_PI / 180) * c.eye.z * std::sqrt(2.0) * (1 - 1.0 / 256) / k;
    EXPECT_NEAR(fr.slabs[0].region.x1, half, 1e-6);
    EXPECT_NEAR(fr.slabs[0].region.y0, -half, 1e-6);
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
    EXPECT_EQ(s.counters.get("intermediate_texels"), double(inter->width()) * inter->height());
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
