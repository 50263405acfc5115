// SPDX-License-Identifier: MIT
// `sw` at the default --sw-scale 1 against `rt` on scenes with edges and parallax (fruit, depth, a box of six slabs
// of fruit), every basis and the standard views: within one level at most pixels and a PSNR floor; a hand case whose
// reconstruction is known exactly; a held-out real view (Lego Knights) from a node's own position.
#include "lumigraph/analysis/held_out_evaluation.h"
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/io/import/light_field_import.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/synthesize.h"
#include "support/image_compare.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

Image render(const char* method, const LightField& lf, Basis basis, const Camera& c, FrameStats* stats = nullptr) {
    WorkerPool pool(2);
    RenderOptions o;
    o.basis = basis;
    Image out;
    const FrameStats st = make_renderer(method, lf, o, pool)->render(c, out);
    if (stats) *stats = st;
    return out;
}

const LightField& scene_light_field(const std::string& scene, bool box) {
    static std::vector<std::pair<std::string, LightField>> cache;
    const std::string key = scene + (box ? "/box" : "");
    for (const auto& [name, lf] : cache)
        if (name == key) return lf;
    WorkerPool pool(2);
    const auto s = make_scene(scene);
    cache.emplace_back(key,
                       synthesize_light_field(*s,
                                              box ? box_slab_geometries(6, 8, 8, 48, 48)
                                                  : std::vector<SlabGeometry>{benchmark_slab_geometry(8, 8, 64, 64)},
                                              pool));
    return cache.back().second;
}

struct Case {
    std::string scene;
    bool box = false;
    NamedView view;
};

std::vector<Case> cases() {
    const Size s{128, 128};
    const SlabGeometry one = benchmark_slab_geometry(8, 8, 64, 64);
    std::vector<Case> out;
    for (const char* scene : {"fruit", "depth"}) {
        out.push_back({scene, false, {"paper", on_axis_view(s)}});
        out.push_back({scene, false, {"off_axis", off_axis_view(s)}});
        out.push_back({scene, false, {"rolled", rolled_view(s)}});
        out.push_back({scene, false, {"wide", wide_view(s)}});
        out.push_back({scene, false, {"film_plane", film_plane_view(one, {0.5, -0.3, 2.6}, s)}});
    }
    const char* box_names[] = {"box_front", "box_two_faces", "box_corner"};
    const std::vector<Camera> box = box_views(s);
    for (std::size_t n = 0; n < box.size(); ++n) out.push_back({"fruit", true, {box_names[n], box[n]}});
    return out;
}

/// The floors of the brief: 45 dB for the constant basis (its jumps fall between film pixels), 50 dB otherwise;
/// at most 1% of the pixels more than one level off.
double psnr_floor(Basis b) {
    return b == Basis::constant ? 45.0 : 50.0;
}

} // namespace

TEST(SwExactness, AgreesWithRtOnScenesWithEdgesAndParallax) {
    for (const Case& c : cases())
        for (Basis b : all_bases) {
            const LightField& lf = scene_light_field(c.scene, c.box);
            FrameStats rt_stats, sw_stats;
            const Image rt = render("rt", lf, b, c.view.camera, &rt_stats),
                        sw = render("sw", lf, b, c.view.camera, &sw_stats);
            const double p = psnr(rt, sw);
            const int off = pixels_off_by_more_than(rt, sw, 1), n = rt.width() * rt.height();
            std::printf("[ sw vs rt ] %-6s %-14s %-9s %6.2f dB, max %3d, %5.2f%% of pixels off by more than 1\n",
                        c.scene.c_str(), c.view.name.c_str(), basis_name(b), p, max_channel_difference(rt, sw),
                        100.0 * off / n);
            EXPECT_GE(p, psnr_floor(b)) << c.scene << " " << c.view.name << " " << basis_name(b);
            EXPECT_LE(off, n / 100) << c.scene << " " << c.view.name << " " << basis_name(b);
            EXPECT_EQ(sw_stats.covered, rt_stats.covered) << c.scene << " " << c.view.name << " " << basis_name(b);
        }
}

TEST(SwExactness, TwoNodeMirrorRampsFollowRt) {
    // Two node columns; node column 0 sees red rising across the UV plane, column 1 the mirror ramp. Along a film row
    // of the paper's view bilinear reconstruction is (1 - sigma) r0(mu) + sigma r1(mu): quadratic in the column, and
    // the constant basis jumps where sigma = 1/2. One texel per UV sample warped linearly cannot follow either.
    constexpr int nu = 4;
    SlabGeometry g = benchmark_slab_geometry(2, 2, nu, 2);
    Slab slab = Slab::allocate(g);
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 2; ++i) {
            Rgba8* img = slab.mutable_node_image(i, k);
            for (int v = 0; v < 2; ++v)
                for (int u = 0; u < nu; ++u) {
                    const int r = 255 * (i == 0 ? u : nu - 1 - u) / (nu - 1);
                    img[v * nu + u] = {std::uint8_t(r), std::uint8_t(40 * k), 0, 255};
                }
        }
    std::vector<Slab> slabs;
    slabs.push_back(std::move(slab));
    const LightField lf(std::move(slabs));
    for (Basis b : all_bases)
        for (const Size size : {Size{8, 2}, Size{64, 16}, Size{97, 31}}) {
            const Camera c = on_axis_view(size);
            const Image rt = render("rt", lf, b, c), sw = render("sw", lf, b, c);
            EXPECT_LE(max_channel_difference(rt, sw), 1) << basis_name(b) << " " << size.width;
        }
}

TEST(SwExactness, HeldOutLegoKnightsViewMatchesRt) {
    const std::filesystem::path data = std::filesystem::path(LUMIGRAPH_SHARED_DATA) / "lego-knights-17x17";
    if (!std::filesystem::is_directory(data)) GTEST_SKIP() << data << " is absent";
    WorkerPool pool(2);
    const LightField full = import_light_field(data.string(), {}, pool).light_field;
    const LightField kept = even_node_light_field(full);
    const SlabGeometry& g = full.slab(0).geometry();
    // Held-out nodes near the grid's middle and far from node 0 (the loss grew with the node index).
    for (const auto& [i, k] : {std::pair{9, 9}, std::pair{15, 13}, std::pair{3, 11}}) {
        const Vec3 p = g.node_position(i, k);
        const Camera c = st_plane_camera(g, p.x, p.y);
        Image truth(g.nu, g.nv);
        std::memcpy(truth.data(), full.slab(0).node_image(i, k), g.node_pixels() * sizeof(Rgba8));
        const Image rt = render("rt", kept, Basis::bilinear, c), sw = render("sw", kept, Basis::bilinear, c);
        const double p_rt = psnr(rt, truth), p_sw = psnr(sw, truth);
        std::printf("[ held out ] node (%d, %d): rt %.2f dB, sw %.2f dB, sw vs rt %.2f dB\n", i, k, p_rt, p_sw,
                    psnr(sw, rt));
        EXPECT_GE(p_sw, p_rt - 0.3) << i << "," << k;
        EXPECT_GE(psnr(sw, rt), 45.0) << i << "," << k;
    }
}

TEST(SwExactness, AgreesWithRtThroughAFocalPlaneFromAnyEye) {
    // A focal plane off the UV plane moves each node's lookups by its own fraction of a sample: the intermediate's
    // texels straddle the node images' samples, and the warp's linear blend misses the kink of the bilinear UV
    // reconstruction there unless the grid is fine enough for the images' curvature. The eyes near the ST plane are
    // where the ST rule alone asks for one texel per sample (measured 34.9-37.3 dB before the curvature rule).
    const LightField& lf = scene_light_field("fruit", false);
    std::vector<NamedView> views = eye_anywhere_views();
    views.push_back({"off_axis", off_axis_view({48, 40})});
    for (const NamedView& v : views)
        for (const auto& [focal, aperture] : std::vector<std::pair<double, double>>{{-0.3, 0}, {0.4, 0}, {-0.3, 2}})
            for (Basis b : all_bases) {
                Camera c = v.camera;
                c.focal_plane_z = focal;
                c.aperture = aperture;
                FrameStats rt_stats, sw_stats;
                const Image rt = render("rt", lf, b, c, &rt_stats), sw = render("sw", lf, b, c, &sw_stats);
                const double p = psnr(rt, sw);
                std::printf("[ lens sw vs rt ] %-19s focal %5.2f aperture %3.1f %-9s %6.2f dB, max %3d\n",
                            v.name.c_str(), focal, aperture, basis_name(b), p, max_channel_difference(rt, sw));
                EXPECT_EQ(sw_stats.covered, rt_stats.covered) << v.name << " " << basis_name(b);
                // Measured 47.9-64 dB: where both rules ask for more than sw_max_texels_per_sample the worst is a
                // focal plane between the planes seen from afar (--sw-scale 2: 54 dB). The constant basis's pieces
                // hold without a widened kernel (45.8-62.7 dB, 29.8 uncut); its widened box jumps inside the warp's
                // texels (41.5-57.2 dB).
                const double floor = b != Basis::constant ? 47.0 : aperture > 1 ? 41.0 : 45.0;
                EXPECT_GE(p, floor) << v.name << " focal " << focal << " aperture " << aperture << " " << basis_name(b);
            }
}
