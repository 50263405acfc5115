// SPDX-License-Identifier: MIT
// `gl` against `rt` for every basis, views over borders and several slabs; plane truth; tiles, pipes and
// statistics.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/analysis/tile_access.h"
#include "lumigraph/core/error.h"
#include "lumigraph/lightfield/camera_paths.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/gl/egl_context.h"
#include "lumigraph/render/gl/gl_renderer.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"
#include "support/frames.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

/// The standard views, and eyes on or below the ST plane (pieces on the UV plane).
std::vector<Camera> one_slab_views() {
    std::vector<Camera> v = standard_views({64, 64}, {64, 48}, {50, 50}, {48, 48}, {48, 40});
    for (const NamedView& n : eye_anywhere_views()) v.push_back(n.camera);
    return v;
}

std::vector<Camera> box_of_slabs_views() {
    std::vector<Camera> v = box_views({48, 40});
    for (const NamedView& n : inside_box_views()) v.push_back(n.camera);
    return v;
}

GlOptions gl_options(int pipes = 1, int tiles = 1, double cache_mb = 64) {
    GlOptions o;
    o.pipes = pipes;
    o.tiles = tiles;
    o.cache_mb = cache_mb;
    return o;
}

RenderOptions gl_options(Basis b, int pipes = 1, int tiles = 1, double cache_mb = 64) {
    return {b, {}, gl_options(pipes, tiles, cache_mb).values()};
}

} // namespace

TEST(GlRenderer, MatchesRtForEveryBasisOnOneSlabAndOnABoxOfSlabs) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField one = ramp_noise_light_field({benchmark_slab_geometry(8, 8, 32, 32)}, 1);
    const LightField box = ramp_noise_light_field(box_slab_geometries(6, 6, 6, 32, 32), 2);
    for (Basis b : all_bases) {
        for (const auto& [lf, views] : {std::pair{&one, one_slab_views()}, std::pair{&box, box_of_slabs_views()}}) {
            RtRenderer rt(*lf, {b, {}}, pool);
            GlRenderer gl(*lf, gl_options(b, 1, 2), pool);
            for (const Camera& c : views) {
                FrameStats want_stats, got_stats;
                const Image want = render_frame(rt, c, &want_stats), got = render_frame(gl, c, &got_stats);
                const std::string what = std::string(basis_name(b)) + " " + std::to_string(lf->slab_count()) + " slabs";
                // Measured on llvmpipe (Mesa 22.3.6): 60.2 to 77 dB, every difference one level (rounding).
                EXPECT_GE(psnr(got, want), 57.0) << what;
                EXPECT_LE(max_channel_difference(got, want), 1) << what;
                // The same covered pixels, exactly, and the same count of them.
                EXPECT_EQ(coverage_mask(got, Rgba8{}), coverage_mask(want, Rgba8{})) << what;
                EXPECT_EQ(got_stats.covered, want_stats.covered) << what;
                EXPECT_GT(pixels_unlike(want, Rgba8{}), c.width * c.height / 10);
            }
        }
    }
}

TEST(GlRenderer, NodeCameraReturnsItsNodeImageExactly) {
    // The eye on the ST plane at a node: every ray crosses the plane there, so the interpolating bases give the node
    // image itself; the pieces lie on the UV plane (tile_pieces.h), tiled or not, in any pipe.
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const SlabGeometry g = benchmark_slab_geometry(5, 4, 16, 12);
    const LightField lf = noise_light_field({g}, 3);
    for (Basis b : {Basis::constant, Basis::linear, Basis::bilinear}) {
        GlRenderer untiled(lf, gl_options(b, 1, 1), pool), tiled(lf, gl_options(b, 2, 3), pool);
        for (const auto& [i, k] : {std::pair{0, 0}, std::pair{2, 1}, std::pair{4, 3}}) {
            Image want(g.nu, g.nv);
            std::memcpy(want.data(), lf.slab(0).node_image(i, k), g.node_pixels() * sizeof(Rgba8));
            for (GlRenderer* gl : {&untiled, &tiled}) {
                FrameStats stats;
                const Image got = render_frame(*gl, node_camera(g, i, k), &stats);
                EXPECT_EQ(max_channel_difference(got, want), 0) << basis_name(b) << " " << i << k;
                EXPECT_EQ(stats.covered, stats.pixels) << basis_name(b) << " " << i << k;
            }
        }
    }
}

TEST(GlRenderer, PlaneOnTheUvPlaneReconstructsItsTruthWithinTwoLevels) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const auto scene = make_scene("plane");
    const LightField lf = synthesize_light_field(*scene, {benchmark_slab_geometry(8, 8, 128, 128)}, pool);
    const Camera cameras[] = {
        benchmark_camera(64, 64),
        Camera::look_at({0.5, -0.4, 2.6}, {0.1, 0.1, 0}, {0, 1, 0}, 30, 64, 56),
    };
    for (Basis b : all_bases) {
        GlRenderer gl(lf, gl_options(b, 2, 2), pool);
        for (const Camera& c : cameras) {
            const Image truth = render_truth(*scene, c, pool);
            const Image img = render_frame(gl, c);
            const CoveredDifference d = rgb_difference_where_covered(img, truth); // (alpha 0: outside the slab)
            EXPECT_GT(d.covered, c.width * c.height / 3) << basis_name(b);
            EXPECT_LE(d.worst, 2) << basis_name(b);
        }
    }
}

TEST(GlRenderer, TiledUntiledAndAnyPipeCountGiveIdenticalImages) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField lf = ramp_noise_light_field(box_slab_geometries(2, 8, 8, 32, 32), 3);
    const std::vector<Camera> views = {Camera::look_at({0.3, -0.2, 3.2}, {0, 0, -0.1}, {0, 1, 0}, 45, 64, 64),
                                       Camera::look_at({0.0, 0.0, 6.0}, {0, 0, -0.1}, {0, 1, 0}, 60, 48, 48)};
    for (Basis b : all_bases) {
        GlRenderer reference(lf, gl_options(b, 1, 1), pool);
        GlRenderer tiled(lf, gl_options(b, 1, 4), pool);
        GlRenderer piped(lf, gl_options(b, 3, 3, 1), pool); // 3 pipes, 3x3 tiles, a 1 MiB cache that thrashes
        for (const Camera& c : views) {
            const Image want = render_frame(reference, c);
            EXPECT_EQ(render_frame(tiled, c), want) << basis_name(b);
            EXPECT_EQ(render_frame(piped, c), want) << basis_name(b);
        }
    }
}

// texture-filter 1: the pipes' sums add exactly in any order, so any pipe count gives the same image. A tile count
// need not (each tile's quads interpolate their own texture coordinates): it covers the same pixels, within a level.
// Its bounds against rt: method_agreement_test.
TEST(GlRenderer, TextureFilterGivesIdenticalImagesForAnyPipeCountAndCloseOnesTiled) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField lf = ramp_noise_light_field(box_slab_geometries(2, 8, 8, 32, 32), 3);
    const LightField opaque = smooth_light_field({benchmark_slab_geometry(8, 8, 32, 32)});
    for (const LightField* field : {&lf, &opaque})
        for (Basis b : all_bases) {
            GlOptions one = gl_options(1, 1), three = gl_options(3, 1, 1), tiles = gl_options(1, 3);
            one.texture_filter = three.texture_filter = tiles.texture_filter = true;
            GlRenderer reference(*field, {b, {}, one.values()}, pool);
            GlRenderer piped(*field, {b, {}, three.values()}, pool); // a 1 MiB cache that thrashes
            GlRenderer tiled(*field, {b, {}, tiles.values()}, pool);
            for (const Camera& c : {Camera::look_at({0.3, -0.2, 3.2}, {0, 0, -0.1}, {0, 1, 0}, 45, 64, 64),
                                    Camera::look_at({0.0, 0.0, 6.0}, {0, 0, -0.1}, {0, 1, 0}, 60, 48, 48)}) {
                const Image want = render_frame(reference, c);
                EXPECT_GT(pixels_unlike(want, Rgba8{}), 0) << basis_name(b);
                EXPECT_EQ(render_frame(piped, c), want) << basis_name(b);
                const Image got = render_frame(tiled, c);
                EXPECT_EQ(coverage_mask(got, Rgba8{}), coverage_mask(want, Rgba8{})) << basis_name(b);
                EXPECT_LE(max_channel_difference(got, want), 1) << basis_name(b);
            }
        }
}

TEST(GlRenderer, StatisticsEqualTheGlFreeAnalysisAlongAPath) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const std::vector<SlabGeometry> geometries{benchmark_slab_geometry(8, 8, 32, 32)};
    const LightField lf = ramp_noise_light_field(geometries, 4);
    const std::vector<Camera> path = make_camera_path(PathKind::wobble, geometries[0], 12, 48, 48, 36);
    for (int pipes : {1, 2}) {
        GlOptions o = gl_options(pipes, 4, 1);
        o.max_texture_objects = 64;
        GlRenderer gl(lf, {Basis::bilinear, {}, o.values()}, pool);
        std::vector<TexelStats> got;
        gl.render_sequence(path, [&](std::size_t, const Image&, const FrameStats& s) {
            EXPECT_TRUE(s.counters.has("used"));
            got.push_back(TexelStats::from(s.counters));
        });
        const std::vector<TexelStats> want = analyze_tile_access(geometries, path, Basis::bilinear, o);
        ASSERT_EQ(got.size(), want.size());
        for (std::size_t n = 0; n < got.size(); ++n) {
            EXPECT_EQ(got[n].used, want[n].used) << n;
            EXPECT_EQ(got[n].bound, want[n].bound) << n;
            EXPECT_EQ(got[n].added, want[n].added) << n;
            EXPECT_EQ(got[n].dropped, want[n].dropped) << n;
            EXPECT_EQ(got[n].uploaded, want[n].uploaded) << n;
            EXPECT_GT(got[n].used, 0) << n;
        }
    }
}

TEST(GlRenderer, AStillCameraUsesNoNewOrOldTexelsAfterTheFirstFrame) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField lf = ramp_noise_light_field({benchmark_slab_geometry(8, 8, 32, 32)}, 5);
    GlRenderer gl(lf, gl_options(Basis::cubic, 2, 4), pool);
    const std::vector<Camera> still(4, Camera::look_at({0.2, 0.1, 2.8}, {0, 0, 0}, {0, 1, 0}, 36, 48, 48));
    std::vector<FrameStats> stats;
    std::vector<Image> images;
    gl.render_sequence(still, [&](std::size_t, const Image& img, const FrameStats& s) {
        stats.push_back(s);
        images.push_back(img);
    });
    ASSERT_EQ(stats.size(), 4u);
    EXPECT_GT(TexelStats::from(stats[0].counters).used, 0);
    EXPECT_EQ(TexelStats::from(stats[0].counters).added, TexelStats::from(stats[0].counters).used);
    EXPECT_GT(TexelStats::from(stats[0].counters).uploaded, 0);
    for (std::size_t n = 1; n < stats.size(); ++n) {
        EXPECT_EQ(TexelStats::from(stats[n].counters).added, 0) << n;
        EXPECT_EQ(TexelStats::from(stats[n].counters).dropped, 0) << n;
        EXPECT_EQ(TexelStats::from(stats[n].counters).uploaded, 0) << n; // everything fits: the cache holds the frame
        EXPECT_EQ(TexelStats::from(stats[n].counters).bound, TexelStats::from(stats[n].counters).used) << n;
        EXPECT_EQ(images[n], images[0]) << n;
    }
}

TEST(GlRenderer, RejectsAbsurdOptionsNamingThem) {
    const LightField lf = ramp_noise_light_field({benchmark_slab_geometry(4, 4, 8, 8)}, 6);
    WorkerPool pool(1);
    auto message = [&](const RenderOptions& o) {
        try {
            GlRenderer gl(lf, o, pool);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    // The library names the option and the value; the CLI names its flag (bad_input_test).
    EXPECT_NE(message(gl_options(Basis::bilinear, 0)).find("pipes = 0 is outside [1, 64]"), std::string::npos);
    EXPECT_NE(message(gl_options(Basis::bilinear, 1, 0)).find("tiles = 0"), std::string::npos);
    EXPECT_NE(message(gl_options(Basis::bilinear, 1, 1, 1e9)).find("cache-mb = 1000000000"), std::string::npos);
}
