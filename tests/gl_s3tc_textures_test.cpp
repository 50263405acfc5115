// SPDX-License-Identifier: MIT
// gl's S3TC textures: a BC1 or BC3 light field's blocks uploaded as compressed textures (texture-filter 1) render
// what its decoded samples render, within the GL's own S3TC decoding, for 8 (BC1) or 4 (BC3) times fewer bytes.
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/render/tiled/texel_stats.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/views.h"

#include <gtest/gtest.h>

namespace lumigraph {
namespace {

/// Fruit on 7x6 nodes of 42x38 samples: neither side a whole number of blocks, so edge blocks are cut, and 3 tiles
/// start off block boundaries along both (u at 14 and 28, v at 13 and 26).
const LightField& fruit() {
    static const LightField lf = [] {
        WorkerPool pool(2);
        return synthesize_light_field(*make_scene("fruit"), {benchmark_slab_geometry(7, 6, 42, 38)}, pool, {});
    }();
    return lf;
}

/// The fruit encoded with `codec` and decoded again: the samples, and the blocks they came from.
LightField encoded_fruit(Codec codec) {
    WorkerPool pool(2);
    const CompressedSlab c =
        codec == Codec::bc3 ? encode_bc3(fruit().slab(0), {}, pool) : encode_bc1(fruit().slab(0), {}, pool);
    std::vector<Slab> slabs;
    slabs.push_back(decode_compressed_slab(c, pool, "test"));
    return LightField(std::move(slabs));
}

struct Frames {
    std::vector<Image> images;
    std::vector<std::int64_t> covered;
    TexelStats texels;
};

/// gl frames of `views` in one renderer (so the texture cache carries tiles from frame to frame).
Frames render(const LightField& lf, const std::vector<Camera>& views, int tiles, bool filtered, bool s3tc) {
    WorkerPool pool(2);
    RenderOptions o;
    o.basis = Basis::bilinear;
    o.background = Rgba8{10, 20, 30, 40};
    o.method.set("tiles", tiles);
    o.method.set("texture-filter", filtered ? 1 : 0);
    o.method.set("s3tc-textures", s3tc ? 1 : 0);
    auto r = make_renderer("gl", lf, o, pool);
    Frames f;
    for (const Camera& c : views) {
        Image out;
        const FrameStats stats = r->render(c, out);
        f.images.push_back(std::move(out));
        f.covered.push_back(stats.covered);
        f.texels += TexelStats::from(stats.counters);
    }
    return f;
}

std::vector<Camera> views() {
    std::vector<Camera> v = test::standard_views({40, 40}, {48, 32}, {40, 40}, {40, 40}, {40, 40});
    v.push_back(Camera::look_at({0.3, -0.2, 1.6}, {0.4, -0.3, 0}, {0, 1, 0}, 12, 40, 40)); // a close-up
    return v;
}

} // namespace

TEST(GlS3tcTextures, RenderWhatTheDecodedSamplesRenderForAFractionOfTheBytes) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    if (!test::gl_samples_s3tc()) GTEST_SKIP() << "this GL samples no S3TC textures (GL_EXT_texture_compression_s3tc)";
    for (const Codec codec : {Codec::bc1, Codec::bc3}) {
        const LightField lf = encoded_fruit(codec);
        ASSERT_TRUE(lf.slab(0).s3tc_blocks().bytes) << codec_name(codec);
        for (const int tiles : {1, 3}) {
            const Frames samples = render(lf, views(), tiles, true, false);
            const Frames blocks = render(lf, views(), tiles, true, true);
            for (std::size_t v = 0; v < views().size(); ++v) {
                const std::string what =
                    std::string(codec_name(codec)) + " tiles " + std::to_string(tiles) + " view " + std::to_string(v);
                EXPECT_EQ(blocks.covered[v], samples.covered[v]) << what;
                EXPECT_GT(blocks.covered[v], 0) << what;
                EXPECT_EQ(test::coverage_mask(blocks.images[v], Rgba8{10, 20, 30, 40}),
                          test::coverage_mask(samples.images[v], Rgba8{10, 20, 30, 40}))
                    << what;
                // The GL decodes S3TC with its own rounding: up to 2 levels from libsquish's (BC3's alpha ramp).
                EXPECT_LE(test::max_channel_difference(blocks.images[v], samples.images[v]), 2) << what;
            }
            // The same tiles go up, widened to whole blocks: BC1 half a byte a texel, BC3 one, against 4; a block
            // that the image's edge cuts is sent whole (a tile of 14 texels there sends 16).
            EXPECT_GT(samples.texels.uploaded, 0);
            EXPECT_GE(blocks.texels.uploaded, samples.texels.uploaded);
            const double per_texel = codec == Codec::bc3 ? 1.0 : 0.5;
            EXPECT_GE(blocks.texels.uploaded_mib, blocks.texels.uploaded * per_texel) << codec_name(codec);
            EXPECT_LE(blocks.texels.uploaded_mib, blocks.texels.uploaded * per_texel * (16.0 / 14) * (16.0 / 13))
                << codec_name(codec);
            EXPECT_NEAR(samples.texels.uploaded_mib, samples.texels.uploaded * 4, 1e-9);
            if (tiles == 1) {
                // Whole node images, 42x38 texels = 11x10 blocks (44x40 texels of block storage).
                EXPECT_NEAR(blocks.texels.uploaded / samples.texels.uploaded, 1.0, 1e-12);
                EXPECT_NEAR(samples.texels.uploaded_mib / blocks.texels.uploaded_mib,
                            42.0 * 38 * 4 / (11 * 10 * double(s3tc_block_bytes(codec))), 1e-9);
            }
        }
    }
}

TEST(GlS3tcTextures, TheExactPathUploadsSamples) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    // The exact path fetches integer texels, which S3TC cannot give: s3tc-textures changes nothing there.
    const LightField lf = encoded_fruit(Codec::bc1);
    const Frames off = render(lf, views(), 3, false, false);
    const Frames on = render(lf, views(), 3, false, true);
    for (std::size_t v = 0; v < views().size(); ++v)
        EXPECT_EQ(test::max_channel_difference(on.images[v], off.images[v]), 0) << "view " << v;
    EXPECT_GT(on.texels.uploaded, 0);
    EXPECT_NEAR(on.texels.uploaded_mib, on.texels.uploaded * 4, 1e-9);
}

} // namespace lumigraph
