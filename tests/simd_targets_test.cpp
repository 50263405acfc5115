// SPDX-License-Identifier: MIT
// The rt and sw oracle and bit-exactness checks under every Highway target compiled in and supported by this CPU
// (AVX3, AVX2, SSE4, SSSE3 and SCALAR in the release build on an AVX-512 host; the sanitizer builds leave the SSE
// ones out), each with dynamic dispatch forced to it, so that the paths the host's
// best target never takes (AVX2's generic table lookups, the scalar half-by-half sums) are tested too.
#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/synthesize.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/simd_targets.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

Image render(const std::string& method, const LightField& lf, Basis basis, const Camera& c, bool windows = true,
             FrameStats* stats = nullptr) {
    WorkerPool pool(2);
    RenderOptions o;
    o.basis = basis;
    o.background = {1, 2, 3, 4};
    o.method.set("windows", windows ? 1 : 0);
    Image out;
    const FrameStats st = make_renderer(method, lf, o, pool)->render(c, out);
    if (stats) *stats = st;
    return out;
}

std::vector<Camera> views() {
    std::vector<Camera> v = standard_views({67, 45}, {64, 48}, {50, 50}, {40, 40}, {48, 40});
    v.push_back(Camera::look_at({0.1, 0.05, 0.8}, {0, 0, 0}, {0, 1, 0}, 60, 40, 36)); // eye between the planes
    return v;
}

} // namespace

TEST(SimdTargets, DispatchFollowsTheForcedTarget) {
    for_each_simd_target([](const std::string& name) {
        EXPECT_EQ(detail::rt_simd_target(), name);
        EXPECT_EQ(detail::sw_simd_target(), name);
    });
}

TEST(SimdTargets, RtMatchesTheOracleAndWindowsGiveTheBitsOfGathers) {
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 1);
    for_each_simd_target([&](const std::string&) {
        for (Basis b : all_bases)
            for (const Camera& c : views()) {
                const Image fast = render("rt", lf, b, c), ref = reconstruct_reference(lf, b, c, {1, 2, 3, 4});
                EXPECT_LE(pixels_off_by_more_than(fast, ref, 1), c.width * c.height / 500) << basis_name(b);
                const Image gathered = render("rt", lf, b, c, false);
                EXPECT_LE(max_channel_difference(fast, gathered), b == Basis::cubic ? 1 : 0) << basis_name(b);
            }
    });
}

TEST(SimdTargets, SwFollowsRtAndItsFastPathsItsGeneralOnes) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(9, 7, 24, 20)});
    const LightField box = smooth_light_field(box_slab_geometries(6, 6, 5, 16, 12));
    for_each_simd_target([&](const std::string&) {
        for (Basis b : all_bases) {
            for (const Camera& c : views()) {
                FrameStats rs, ss, gs;
                const Image rt = render("rt", lf, b, c, true, &rs), sw = render("sw", lf, b, c, true, &ss);
                const Image general = render("sw", lf, b, c, false, &gs);
                EXPECT_EQ(ss.covered, rs.covered) << basis_name(b);
                EXPECT_EQ(gs.covered, rs.covered) << basis_name(b);
                EXPECT_LE(max_channel_difference(sw, rt), 1) << basis_name(b);
                EXPECT_LE(max_channel_difference(sw, general), 1) << basis_name(b);
            }
            for (const Camera& c : box_views({40, 32})) {
                FrameStats rs, ss;
                const Image rt = render("rt", box, b, c, true, &rs), sw = render("sw", box, b, c, true, &ss);
                EXPECT_EQ(ss.covered, rs.covered) << basis_name(b);
                EXPECT_LE(max_channel_difference(sw, rt), 1) << basis_name(b);
            }
        }
    });
}

TEST(SimdTargets, RolledPatchesGiveTheBitsOfGathers) {
    // Rolled flat films render (rt) and warp (sw) by patches read from tiles where their footprint fits, else by
    // gathers (rt_renderer_test.cpp, sw_renderer_test.cpp): at node images coarser than, about as fine as and much
    // finer than the film, every target gives the bits of its gathers and general warp (cubic: within a level at the
    // grid border, as for windows).
    // Node images smaller than a tile (6x3) gather.
    const LightField fine = noise_light_field({benchmark_slab_geometry(5, 5, 192, 160)}, 5);
    const LightField tiny = noise_light_field({benchmark_slab_geometry(5, 5, 6, 3)}, 6);
    for_each_simd_target([&](const std::string& name) {
        const int lanes = name.rfind("AVX3", 0) == 0 ? 16 : name == "AVX2" ? 8 : 4;
        for (const std::string method : {"rt", "sw"})
            for (Basis b : all_bases)
                for (const double degrees : {30.0, 80.0, 200.0}) // (80: AVX2's 8-row tiles)
                    for (const auto& [lf, size] :
                         {std::pair{&fine, 242}, std::pair{&fine, 102}, std::pair{&fine, 42}, std::pair{&tiny, 60}}) {
                        const double a = degrees * M_PI / 180;
                        const Camera c = Camera::look_at({0.1, -0.05, 3.0}, {0.1, -0.05, 0},
                                                         {std::sin(a), std::cos(a), 0}, 25, size, size - 3);
                        FrameStats stats;
                        const Image fast = render(method, *lf, b, c, true, &stats),
                                    general = render(method, *lf, b, c, false);
                        EXPECT_LE(max_channel_difference(fast, general), b == Basis::cubic ? 1 : 0)
                            << method << " " << basis_name(b) << " " << degrees << " " << size << " " << name;
                        EXPECT_EQ(coverage_mismatches(fast, general), 0) << method << " " << name;
                        // Tiles serve the fine images' rolled patches where they fit (AVX2's 4 columns: at 242
                        // only, and at 80 degrees its 8-row tiles at 102).
                        const bool tiled = lf == &fine && b != Basis::linear && b != Basis::constant &&
                                           ((size == 242 && lanes >= 8) || (size == 102 && lanes == 16) ||
                                            (size == 102 && lanes == 8 && degrees == 80.0));
                        if (tiled)
                            EXPECT_GT(stats.counters.get("windowed_vectors"),
                                      stats.counters.get("simd_vectors") * 8 / 10)
                                << method << " " << basis_name(b) << " " << degrees << " " << size << " " << name;
                    }
    });
}

TEST(SimdTargets, NodeCamerasReturnTheirNodeImagesExactly) {
    const SlabGeometry g = benchmark_slab_geometry(5, 4, 16, 12);
    const LightField lf = noise_light_field({g}, 3);
    for_each_simd_target([&](const std::string&) {
        for (const std::string method : {"rt", "sw"})
            for (Basis b : {Basis::constant, Basis::linear, Basis::bilinear}) {
                const Image got = render(method, lf, b, node_camera(g, 3, 2));
                Image want(g.nu, g.nv);
                std::memcpy(want.data(), lf.slab(0).node_image(3, 2), g.node_pixels() * sizeof(Rgba8));
                EXPECT_EQ(max_channel_difference(got, want), 0) << method << " " << basis_name(b);
            }
    });
}

TEST(SimdTargets, EveryTargetGivesTheBitsOfTheBest) {
    // Integer sums do not depend on the order of their terms, but the float set-up does not round alike everywhere:
    // targets without FMA (SSSE3, SSE4, SCALAR) round MulAdd twice, so a lane near a cell or texel edge may take the
    // neighbouring Q15 weight. Measured: AVX2 gives AVX3's bits except for a few cubic pixels; every target is
    // within one level of the best, with the same coverage.
    const LightField lf = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 4);
    for (const std::string method : {"rt", "sw"})
        for (Basis b : all_bases)
            for (const Camera& c : views()) {
                Image best;
                for_each_simd_target([&](const std::string& name) {
                    const Image img = render(method, lf, b, c);
                    if (best.width() == 0) {
                        best = img;
                        return;
                    }
                    EXPECT_LE(max_channel_difference(img, best), 1) << method << " " << basis_name(b) << " " << name;
                    EXPECT_EQ(coverage_mismatches(img, best), 0) << method << " " << basis_name(b) << " " << name;
                });
            }
}
