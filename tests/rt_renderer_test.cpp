// SPDX-License-Identifier: MIT
// `rt` against the naive per-ray oracle for every basis, slab layout and view; threads; analytic plane exactness.
#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/rt_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

using namespace lumigraph;

namespace {


/// Node images of seeded noise: every sample independent, so any indexing mistake shows.
LightField noise_light_field(const std::vector<SlabGeometry>& geometries, unsigned seed) {
    std::vector<Slab> slabs;
    std::mt19937 rng(seed);
    for (const SlabGeometry& g : geometries) {
        Slab s = Slab::allocate(g);
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                Rgba8* img = s.mutable_node_image(i, k);
                for (std::size_t p = 0; p < g.node_pixels(); ++p)
                    img[p] = {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
            }
        slabs.push_back(std::move(s));
    }
    return LightField(std::move(slabs));
}

struct Diff {
    int max_channel = 0;
};
Diff diff(const Image& a, const Image& b) {
    Diff d;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            d.max_channel = std::max({d.max_channel, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                                      std::abs(p.a - q.a)});
        }
    return d;
}

Image render_rt(const LightField& lf, Basis basis, const Camera& c, int threads, Rgba8 background = {}) {
    WorkerPool pool(threads);
    RtRenderer r(lf, {basis, background}, pool);
    Image out;
    r.render(c, out);
    return out;
}

std::vector<Camera> test_cameras() {
    return {
        benchmark_camera(67, 45),                                                      // odd size: SIMD tails
        Camera::look_at({0.4, -0.3, 2.6}, {0.1, 0.05, 0}, {0, 1, 0}, 40, 64, 48),      // off-axis
        Camera::look_at({-0.2, 0.3, 3.0}, {0, 0, 0}, {0.5, 1, 0}, 30, 50, 50),        // rolled
        Camera::look_at({0.0, 0.0, 3.5}, {0, 0, 0}, {0, 1, 0}, 60, 40, 40),           // wider than the slab: borders
        Camera::look_at({1.6, 0.2, 2.2}, {0.0, 0.0, 0}, {0, 1, 0}, 45, 48, 40),       // oblique, partly uncovered
    };
}

} // namespace

TEST(RtRenderer, MatchesTheNaiveOracleForEveryBasisAndView) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 1);
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image fast = render_rt(lf, b, c, 2, {1, 2, 3, 4});
            const Image ref = reconstruct_reference(lf, b, c, {1, 2, 3, 4});
            // Float set-up and weights against double: a lane near a cell edge may round the other way.
            int off = 0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const Rgba8 p = fast.at(x, y), q = ref.at(x, y);
                    const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
                    if (d > 1) ++off;
                }
            EXPECT_LE(off, c.width * c.height / 500) << basis_name(b) << " pixels off by more than 1";
        }
}

TEST(RtRenderer, SeveralSlabsFollowTheSlabRuleOfTheOracle) {
    const LightField lf = noise_light_field(box_slab_geometries(6, 6, 5, 16, 12), 2);
    const std::vector<Camera> cams = {
        Camera::look_at({0.5, 0.3, 4.0}, {0, 0, -0.1}, {0, 1, 0}, 40, 48, 40),
        Camera::look_at({4.0, 0.3, 4.0}, {0, 0, -0.1}, {0, 0, 1}, 50, 48, 40),   // between +z and +x
        Camera::look_at({-3.6, -3.6, -3.6}, {0, 0, -0.1}, {0, 0, 1}, 50, 40, 40), // a corner: three faces
    };
    for (Basis b : all_bases)
        for (const Camera& c : cams) {
            const Image fast = render_rt(lf, b, c, 2);
            const Image ref = reconstruct_reference(lf, b, c);
            int off = 0, covered = 0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const Rgba8 p = fast.at(x, y), q = ref.at(x, y);
                    if (q.a || q.r || q.g || q.b) ++covered;
                    if (std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)}) > 1) ++off;
                }
            EXPECT_GT(covered, c.width * c.height / 10);
            EXPECT_LE(off, c.width * c.height / 200) << basis_name(b);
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
        std::int64_t covered = 0;
        for (int y = 0; y < c.height; ++y)
            for (int x = 0; x < c.width; ++x) covered += frame.at(x, y).a != 0; // seeded alpha never sums to 0
        EXPECT_EQ(stats.covered, covered);
    }
}

TEST(RtRenderer, PlaneOnTheUvPlaneReconstructsExactlyFromAnyView) {
    // Every node sees the same smooth texture f(u, v) on the UV plane, so the light field of that plane is exact:
    // any eye ray's colour is f at its UV point, which bilinear UV filtering reproduces up to curvature.
    const SlabGeometry g = benchmark_slab_geometry(16, 16, 128, 128);
    Slab s = Slab::allocate(g);
    auto f = [](double u, double v, int ch) { return 127.5 + 100 * std::sin(2.0 * u + ch) * std::cos(1.5 * v - ch); };
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            for (int l = 0; l < g.nv; ++l)
                for (int j = 0; j < g.nu; ++j) {
                    const Vec3 p = g.sample_position(j, l);
                    s.mutable_node_image(i, k)[l * g.nu + j] = {std::uint8_t(std::lround(f(p.x, p.y, 0))),
                                                                std::uint8_t(std::lround(f(p.x, p.y, 1))),
                                                                std::uint8_t(std::lround(f(p.x, p.y, 2))), 255};
                }
    std::vector<Slab> slabs;
    slabs.push_back(std::move(s));
    const LightField lf(std::move(slabs));
    for (Basis b : all_bases)
        for (const Camera& c : test_cameras()) {
            const Image img = render_rt(lf, b, c, 2);
            int worst = 0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const Rgba8 p = img.at(x, y);
                    if (p.a == 0) continue;
                    const Vec3 r = c.ray_direction(x + 0.5, y + 0.5);
                    const double lambda = -c.eye.z / r.z;
                    const double u = c.eye.x + lambda * r.x, v = c.eye.y + lambda * r.y;
                    if (std::abs(u) > 1 - 1.0 / 128 || std::abs(v) > 1 - 1.0 / 128) continue; // clamped edge half-texel
                    worst = std::max({worst, std::abs(p.r - int(std::lround(f(u, v, 0)))),
                                      std::abs(p.g - int(std::lround(f(u, v, 1)))),
                                      std::abs(p.b - int(std::lround(f(u, v, 2))))});
                }
            EXPECT_LE(worst, 1) << basis_name(b);
        }
}

TEST(RtRenderer, BenchmarkViewCoversEveryPixel) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(4, 4, 8, 8)}, 5);
    const Camera c = benchmark_camera(64, 64);
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
            ASSERT_TRUE(reconstruct_ray(lf, Basis::bilinear, c.eye, c.ray_direction(x + 0.5, y + 0.5)).has_value());
    EXPECT_LE(diff(render_rt(lf, Basis::bilinear, c, 1), reconstruct_reference(lf, Basis::bilinear, c)).max_channel, 1);
}

TEST(RtRenderer, WindowedFetchesGiveTheBitsOfGathers) {
    // Windows replace gathers only where every active lane's texels fit one; the integer sums make both paths equal
    // bit for bit, except cubic at the grid border, where a window sums the folded weights before rounding.
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 6);
    std::vector<Camera> cams = test_cameras();
    cams.push_back(benchmark_camera(96, 80));
    cams.push_back(Camera::look_at({0.0, 0.0, 3.5}, {0, 0, 0}, {0, 1, 0}, 60, 40, 40)); // node images end inside vectors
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
                    worst = std::max(worst, std::abs(int((windowed[p] >> (8 * ch)) & 0xFF) - int((gathered[p] >> (8 * ch)) & 0xFF)));
            EXPECT_LE(worst, b == Basis::cubic ? 1 : 0) << basis_name(b);
            if (b == Basis::constant || b == Basis::bilinear) {
                EXPECT_EQ(windowed, gathered) << basis_name(b);
            }
            if (b != Basis::linear && c.height == 80) {
                EXPECT_GT(used, c.width * c.height / 16 / 2) << basis_name(b); // most vectors of the benchmark view
            }
        }
}
