// SPDX-License-Identifier: MIT
// gl's depth path (--depth stored) against rt's: every basis, eyes anywhere, one slab and a box of slabs, any pipe
// count and cache; the plane off the UV plane against its ray-traced truth; what it refuses.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/compressed_slab.h"
#include "lumigraph/core/error.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/gl/gl_renderer.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "support/frames.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

LightField scene_with_depth(const char* name, const std::vector<SlabGeometry>& geometries) {
    WorkerPool pool(2);
    return synthesize_light_field(*make_scene(name), geometries, pool, {}, true);
}

RenderOptions depth_options(Basis basis, const MethodOptions& method = {}) {
    RenderOptions o{basis, {}, method};
    o.depth = DepthSource::stored;
    return o;
}

RenderOptions gl_depth_options(Basis basis, const GlOptions& gl = {}) {
    return depth_options(basis, gl.values());
}

/// Views of one slab: off-axis (fruit's), rolled, wide, and eyes between the planes and on the ST plane.
std::vector<Camera> one_slab_views() {
    return {Camera::look_at({0.25, -0.15, 3.2}, {0, 0, 0}, {0, 1, 0}, 32, 40, 40), rolled_view({36, 32}),
            wide_view({40, 32}), Camera::look_at({0.1, 0.05, 0.8}, {0, 0, -0.3}, {0, 1, 0}, 60, 32, 30),
            Camera::look_at({0.1, 0.05, 1.0}, {0, 0, 0}, {0, 1, 0}, 60, 32, 30)};
}

/// The images' agreement: every covered pixel alike, within `levels` everywhere and one level at nearly every pixel.
void expect_agree(const Image& got, const Image& want, const std::string& what) {
    EXPECT_EQ(coverage_mask(got, Rgba8{}), coverage_mask(want, Rgba8{})) << what;
    EXPECT_GT(pixels_unlike(want, Rgba8{}), want.width() * want.height() / 20) << what; // (a miss is 0, 0, 0, 0)
    int off = 0, worst = 0;
    for (int y = 0; y < want.height(); ++y)
        for (int x = 0; x < want.width(); ++x) {
            const Rgba8 a = got.at(x, y), b = want.at(x, y);
            const int d =
                std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
            off += d > 1;
            worst = std::max(worst, d);
        }
    EXPECT_LE(off, want.width() * want.height() / 500) << what << ", worst " << worst;
    EXPECT_GE(psnr(got, want), 50.0) << what;
}

} // namespace

TEST(GlDepth, AgreesWithRtsDepthPathForEveryBasisOneSlabAndABoxOfSlabs) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField fruit = scene_with_depth("fruit", {benchmark_slab_geometry(8, 7, 40, 36)});
    const LightField depth = scene_with_depth("depth", {benchmark_slab_geometry(8, 7, 40, 36)});
    const LightField box = scene_with_depth("fruit", box_slab_geometries(6, 6, 6, 32, 32));
    // Some slabs without depth maps (a container may hold them so): those take the plain reconstruction, in both.
    std::vector<Slab> slabs = box.slabs();
    for (std::size_t s = 0; s < slabs.size(); s += 2) slabs[s].set_depth(nullptr, DepthOrigin::unknown, "test");
    const LightField mixed(std::move(slabs));
    // Estimated maps are noisy: noise beyond the same-surface tolerance splits votes and the per-node surface tests.
    const LightField noisy_depth = with_noisy_depth(depth, 0.1f, 5);
    std::vector<Camera> inside;
    for (const NamedView& n : inside_box_views()) inside.push_back(n.camera);
    std::vector<Camera> around = box_views({40, 32});
    around.insert(around.end(), inside.begin(), inside.end());
    for (Basis b : all_bases)
        for (const auto& [name, lf, views] :
             {std::tuple{"fruit", &fruit, one_slab_views()}, std::tuple{"depth", &depth, one_slab_views()},
              std::tuple{"noisy", &noisy_depth, one_slab_views()}, std::tuple{"box", &box, around},
              std::tuple{"mixed", &mixed, around}}) {
            RtRenderer rt(*lf, depth_options(b), pool);
            GlRenderer gl(*lf, gl_depth_options(b), pool);
            for (std::size_t v = 0; v < views.size(); ++v) {
                FrameStats want_stats, got_stats;
                const Image want = render_frame(rt, views[v], &want_stats),
                            got = render_frame(gl, views[v], &got_stats);
                const std::string what = std::string(name) + " " + basis_name(b) + " view " + std::to_string(v);
                expect_agree(got, want, what);
                EXPECT_EQ(got_stats.covered, want_stats.covered) << what;
                std::printf("[ GL-RT ] %-5s %-8s view %zu: %6.1f dB\n", name, basis_name(b), v, psnr(got, want));
            }
        }
}

TEST(GlDepth, AnyPipeCountCacheSizeAndTextureFilterGiveTheSameImage) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField lf = scene_with_depth("fruit", {benchmark_slab_geometry(8, 7, 40, 36)});
    for (Basis b : {Basis::constant, Basis::cubic}) {
        GlRenderer one(lf, gl_depth_options(b), pool);
        GlOptions many;
        many.pipes = 3;
        many.max_texture_objects = 3; // a few node images at a time: every frame uploads again
        GlRenderer three(lf, gl_depth_options(b, many), pool);
        GlOptions filtered;
        filtered.texture_filter = true;
        GlRenderer unit(lf, gl_depth_options(b, filtered), pool);
        for (const Camera& c : one_slab_views()) {
            const Image want = render_frame(one, c);
            EXPECT_EQ(max_channel_difference(render_frame(three, c), want), 0) << basis_name(b);
            EXPECT_EQ(max_channel_difference(render_frame(unit, c), want), 0) << basis_name(b);
        }
        // Frames in flight (submit, then collect): each its own camera's image.
        const std::vector<Camera> views = one_slab_views();
        three.submit(views[0]);
        three.submit(views[1]);
        Image first, second;
        FrameStats stats;
        ASSERT_TRUE(three.collect(first, stats));
        ASSERT_TRUE(three.collect(second, stats));
        EXPECT_EQ(max_channel_difference(first, render_frame(one, views[0])), 0);
        EXPECT_EQ(max_channel_difference(second, render_frame(one, views[1])), 0);
        EXPECT_GT(stats.counters.get("depth_film_ms"), 0.0);
    }
}

TEST(GlDepth, AnS3tcLightFieldsFilteredTexturesGiveItsDecodedSamplesImage) {
    // With texture-filter 1 a BC1 slab's blocks would be uploaded as compressed textures; the depth path fetches the
    // decoded samples themselves, so it renders what rt renders from them.
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField raw = scene_with_depth("fruit", {benchmark_slab_geometry(8, 7, 40, 36)});
    const CompressedSlab c = encode_bc1(raw.slab(0), {}, pool);
    std::vector<Slab> slabs;
    slabs.push_back(decode_compressed_slab(c, pool, "test"));
    slabs[0].set_depth(std::make_shared<const std::vector<float>>(
                           raw.slab(0).depth(), raw.slab(0).depth() + raw.slab(0).geometry().sample_count()),
                       raw.slab(0).depth_origin(), "test");
    const LightField lf(std::move(slabs));
    ASSERT_TRUE(lf.slab(0).s3tc_blocks().bytes);
    GlOptions filtered;
    filtered.texture_filter = true;
    GlRenderer gl(lf, gl_depth_options(Basis::bilinear, filtered), pool),
        exact(lf, gl_depth_options(Basis::bilinear), pool);
    for (const Camera& v : one_slab_views())
        EXPECT_EQ(max_channel_difference(render_frame(gl, v), render_frame(exact, v)), 0);
}

TEST(GlDepth, RefusesTilesALensAndPartialSumsNamingThem) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    WorkerPool pool(2);
    const LightField lf = scene_with_depth("depth", {benchmark_slab_geometry(4, 4, 16, 16)});
    GlOptions tiled;
    tiled.tiles = 2;
    try {
        GlRenderer gl(lf, gl_depth_options(Basis::bilinear, tiled), pool);
        ADD_FAILURE() << "tiles 2 accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tiles must be 1"), std::string::npos) << e.what();
    }
    GlRenderer gl(lf, gl_depth_options(Basis::bilinear), pool);
    Camera lensed = off_axis_view({16, 16});
    lensed.aperture = 2;
    Image out;
    EXPECT_THROW(gl.render(lensed, out), Error);
    FrameStats stats;
    EXPECT_THROW(gl.render_sums(off_axis_view({16, 16}), stats), Error);
    // Still usable after a refusal.
    EXPECT_GT(pixels_unlike(render_frame(gl, off_axis_view({16, 16})), Rgba8{}), 0);
}
