// SPDX-License-Identifier: MIT
// The slab rule for an eye anywhere on the viewing side of the UV plane (slab_rule.h): beyond the ST plane, on it
// (a node camera returns its node image exactly), between the planes; rt against the naive oracle, sw against rt (gl
// against rt: gl_renderer_test).
#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/synthesize.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

const Rgba8 background{1, 2, 3, 4};

Image render(const std::string& method, const LightField& lf, Basis basis, const Camera& c,
             FrameStats* stats = nullptr) {
    WorkerPool pool(2);
    RenderOptions o;
    o.basis = basis;
    o.background = background;
    Image out;
    const FrameStats st = make_renderer(method, lf, o, pool)->render(c, out);
    if (stats) *stats = st;
    return out;
}

} // namespace

TEST(EyeAnywhere, NodeCameraReturnsItsNodeImageExactly) {
    const SlabGeometry g = benchmark_slab_geometry(5, 4, 16, 12);
    const LightField lf = noise_light_field({g}, 3);
    for (const std::string method : {"rt", "sw"})
        for (Basis b : {Basis::constant, Basis::linear, Basis::bilinear})
            for (const auto& [i, k] : {std::pair{0, 0}, std::pair{2, 1}, std::pair{4, 3}, std::pair{1, 3}}) {
                FrameStats stats;
                const Image got = render(method, lf, b, node_camera(g, i, k), &stats);
                Image want(g.nu, g.nv);
                std::memcpy(want.data(), lf.slab(0).node_image(i, k), g.node_pixels() * sizeof(Rgba8));
                EXPECT_EQ(max_channel_difference(got, want), 0) << method << " " << basis_name(b) << " " << i << k;
                EXPECT_EQ(stats.covered, stats.pixels) << method << " " << basis_name(b) << " " << i << k;
            }
}

TEST(EyeAnywhere, RtMatchesTheOracleWithTheEyeBetweenOnAndBeyondTheStPlane) {
    const LightField one = noise_light_field({benchmark_slab_geometry(9, 7, 24, 20)}, 1);
    const LightField box = noise_light_field(box_slab_geometries(6, 6, 5, 16, 12), 2);
    for (Basis b : all_bases) {
        for (const NamedView& v : eye_anywhere_views()) {
            const Image fast = render("rt", one, b, v.camera),
                        ref = reconstruct_reference(one, b, v.camera, background);
            EXPECT_GT(pixels_unlike(ref, background), v.camera.width * v.camera.height / 5) << v.name;
            EXPECT_LE(pixels_off_by_more_than(fast, ref, 1), v.camera.width * v.camera.height / 500)
                << v.name << " " << basis_name(b);
            EXPECT_EQ(coverage_mask(fast, background), coverage_mask(ref, background))
                << v.name << " " << basis_name(b);
        }
        for (const NamedView& v : inside_box_views()) {
            const Image fast = render("rt", box, b, v.camera),
                        ref = reconstruct_reference(box, b, v.camera, background);
            EXPECT_GT(pixels_unlike(ref, background), v.camera.width * v.camera.height / 4) << v.name;
            EXPECT_LE(pixels_off_by_more_than(fast, ref, 1), v.camera.width * v.camera.height / 200)
                << v.name << " " << basis_name(b);
        }
    }
}

TEST(EyeAnywhere, SwFollowsRtWithTheEyeBetweenOnAndBeyondTheStPlane) {
    const LightField one = smooth_light_field({benchmark_slab_geometry(9, 7, 24, 20)});
    const LightField box = smooth_light_field(box_slab_geometries(6, 6, 5, 16, 12));
    for (Basis b : all_bases) {
        std::vector<std::pair<const LightField*, NamedView>> cases;
        for (const NamedView& v : eye_anywhere_views()) cases.push_back({&one, v});
        for (const NamedView& v : inside_box_views()) cases.push_back({&box, v});
        for (const auto& [lf, v] : cases) {
            FrameStats rt_stats, sw_stats;
            const Image rt = render("rt", *lf, b, v.camera, &rt_stats), sw = render("sw", *lf, b, v.camera, &sw_stats);
            EXPECT_GT(rt_stats.covered, 0) << v.name;
            EXPECT_EQ(sw_stats.covered, rt_stats.covered) << v.name << " " << basis_name(b);
            EXPECT_EQ(coverage_mask(sw, background), coverage_mask(rt, background)) << v.name << " " << basis_name(b);
            EXPECT_LE(max_channel_difference(sw, rt), 1) << v.name << " " << basis_name(b);
            EXPECT_GE(psnr(sw, rt), 50.0) << v.name << " " << basis_name(b);
        }
    }
}

TEST(EyeAnywhere, TheObjectSideOfTheUvPlaneSeesNothing) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(9, 7, 24, 20)});
    for (const std::string method : {"rt", "sw"})
        for (const double z : {0.0, -0.5}) {
            FrameStats stats;
            // Looking away from the planes: the rays' lines cross both behind the eye.
            render(method, lf, Basis::bilinear, Camera::look_at({0.1, 0.05, z}, {0, 0, z - 1}, {0, 1, 0}, 60, 32, 32),
                   &stats);
            EXPECT_EQ(stats.covered, 0) << method << " z " << z;
        }
}
