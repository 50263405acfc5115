// SPDX-License-Identifier: MIT
// The decoded-tile cache (render/decoded/): rt and sw over it give the bits of rendering the slab decoded whole, for
// every codec, basis and view (moving views under a small budget, so bands are evicted and decoded again), decode
// only part of a slab where a view needs part, keep within the budget, and refuse an inconsistent payload.
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/compressed_rows.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/decoded/decoded_tile_cache.h"
#include "lumigraph/render/decoded/renderable_light_field.h"
#include "lumigraph/render/decoded/tile_decoding_renderer.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "support/temp_folder.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cstring>
#include <tuple>

namespace lumigraph {
namespace {

/// Fruit on 7x6 nodes of 42x36 samples: sides that are not multiples of the blocks, texture and edges.
const Slab& fruit_slab() {
    static const LightField lf = [] {
        WorkerPool pool(2);
        return synthesize_light_field(*make_scene("fruit"), {benchmark_slab_geometry(7, 6, 42, 36)}, pool, {});
    }();
    return lf.slab(0);
}

struct Encoded {
    std::string name;
    CompressedSlab slab;
};

const std::vector<Encoded>& encodings() {
    static const std::vector<Encoded> all = [] {
        WorkerPool pool(2);
        VqOptions vq;
        vq.codebook_size = 256;
        vq.block = {2, 2, 2, 2};
        VqOptions odd = vq;
        odd.block = {1, 2, 3, 4};
        return std::vector<Encoded>{{"bc1", encode_bc1(fruit_slab(), {}, pool)},
                                    {"bc3", encode_bc3(fruit_slab(), {}, pool)},
                                    {"vq", encode_vq(fruit_slab(), vq, pool)},
                                    {"vq_1x2x3x4", encode_vq(fruit_slab(), odd, pool)}};
    }();
    return all;
}

StoredLightField stored(const CompressedSlab& c) {
    StoredLightField s;
    s.raw.emplace_back();
    s.compressed.emplace_back(c);
    return s;
}

/// Views that move: the paper's, off-axis, rolled, wide, oblique, close-ups that see a few nodes, and eyes on and
/// between the planes (rt then reads every band).
std::vector<Camera> moving_views() {
    std::vector<Camera> v = test::standard_views({40, 40}, {48, 32}, {40, 40}, {40, 40}, {40, 40});
    v.push_back(Camera::look_at({0.3, -0.2, 1.6}, {0.4, -0.3, 0}, {0, 1, 0}, 12, 40, 40));
    v.push_back(Camera::look_at({-0.7, 0.6, 1.3}, {-0.5, 0.5, 0}, {0, 1, 0}, 8, 32, 32));
    v.push_back(Camera::look_at({0.1, 0.2, 0.6}, {0.1, 0.1, 0}, {0, 1, 0}, 50, 32, 32));
    v.push_back(Camera::look_at({0.0, 0.0, 1.0}, {0.05, 0, 0}, {0, 1, 0}, 60, 32, 32));
    v.push_back(benchmark_camera(40, 40)); // back where it started: bands come back
    // Through a lens (every node reads its own UV rows, the kernel widened).
    Camera lens = Camera::look_at({0.3, -0.2, 1.6}, {0.4, -0.3, 0}, {0, 1, 0}, 20, 40, 40);
    lens.focal_plane_z = -0.3;
    v.push_back(lens);
    lens.aperture = 2;
    v.push_back(lens);
    return v;
}

bool same_image(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), std::size_t(a.width()) * a.height() * 4) == 0;
}

/// Renders `views` with `reference` and through `cached` (over `cache`), expecting the same bytes in each frame,
/// where a frame alone fits the budget the resident bands within it, and evictions where `evicts` (else none).
void expect_the_same_renders(Renderer& reference, TileDecodingRenderer& cached, const DecodedTileCache& cache,
                             const std::vector<Camera>& views, bool evicts) {
    std::int64_t decoded = 0, evicted = 0;
    for (std::size_t n = 0; n < views.size(); ++n) {
        Image a, b;
        reference.render(views[n], a);
        const FrameStats s = cached.render(views[n], b);
        EXPECT_TRUE(same_image(a, b)) << "view " << n;
        decoded += std::int64_t(s.counters.get("decoded_tiles"));
        evicted += std::int64_t(s.counters.get("evicted_tiles"));
        EXPECT_TRUE(s.counters.has("decode_ms"));
        if (s.counters.get("over_budget") == 0) {
            EXPECT_LE(cache.resident_bytes(), cache.budget_bytes()) << "view " << n;
        }
    }
    EXPECT_GT(decoded, 0);
    if (evicts)
        EXPECT_GT(evicted, 0) << "the budget was meant to force evictions";
    else
        EXPECT_EQ(evicted, 0);
}

TEST(DecodedTileCache, RowDecodeEqualsWholeDecode) {
    WorkerPool pool(2);
    for (const Encoded& e : encodings()) {
        const Slab whole = decode_compressed_slab(e.slab, pool, e.name);
        const SlabGeometry& g = whole.geometry();
        std::vector<Rgba8> image(g.node_pixels());
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                const int step = 4;
                for (int v0 = 0; v0 < g.nv; v0 += step)
                    decode_node_rows(e.slab, i, k, v0, std::min(g.nv, v0 + step), image.data());
                ASSERT_EQ(std::memcmp(image.data(), whole.node_image(i, k), g.node_pixels() * 4), 0)
                    << e.name << " node " << i << "," << k;
                for (std::size_t n = 0; n < g.node_pixels(); n += 37)
                    ASSERT_EQ(decode_sample(e.slab, i, k, n), whole.node_image(i, k)[n]) << e.name << " sample " << n;
            }
    }
}

TEST(DecodedTileCache, RtAndSwGiveTheBitsOfTheWholeDecodedSlab) {
    WorkerPool pool(2);
    const std::vector<Camera> views = moving_views();
    for (const Encoded& e : encodings()) {
        const LightField whole({decode_compressed_slab(e.slab, pool, e.name)});
        // A budget of a few bands (most frames evict and decode again), and one that holds every band (the whole
        // reservation committed up front, in huge pages).
        for (const bool all_bands : {false, true})
            for (const char* method : {"rt", "sw"})
                for (const Basis basis : {Basis::bilinear, Basis::constant, Basis::linear, Basis::cubic}) {
                    SCOPED_TRACE(all_bands ? "every band" : "a few bands");
                    RenderOptions o;
                    o.basis = basis;
                    DecodedTileCache cache(stored(e.slab), all_bands ? e.slab.geometry.sample_bytes() : 6 * 42 * 4 * 4,
                                           "test", 4);
                    TileDecodingRenderer cached(method, cache, o, pool);
                    const auto reference = make_renderer(method, whole, o, pool);
                    SCOPED_TRACE(e.name + " " + method + " " + basis_name(basis));
                    expect_the_same_renders(*reference, cached, cache, views, !all_bands);
                }
    }
}

TEST(DecodedTileCache, StoredDepthRendersTheBitsOfTheWholeDecodedSlab) {
    // Depth-corrected lookups follow each ray's depth across whole node images (the depth scene's parallax takes them
    // outside the plain lookups' bands: with those alone, most of these renders differ): the cache decodes the plain
    // nodes' whole images (whole_node_bands). A budget of a few node images forces evictions.
    WorkerPool pool(2);
    const LightField with_depth =
        synthesize_light_field(*make_scene("depth"), {benchmark_slab_geometry(7, 6, 42, 36)}, pool, {}, true);
    VqOptions vq;
    vq.codebook_size = 256;
    const std::vector<Encoded> codecs{{"bc1", encode_bc1(with_depth.slab(0), {}, pool)},
                                      {"vq", encode_vq(with_depth.slab(0), vq, pool)}};
    std::vector<Camera> views;
    for (const Camera& c : moving_views())
        if (c.focal_plane_z == 0 && c.aperture == 0) views.push_back(c); // (depth correction has no lens)
    for (const Encoded& e : codecs) {
        ASSERT_TRUE(e.slab.depth) << e.name;
        const LightField whole({decode_compressed_slab(e.slab, pool, e.name)});
        for (const bool all_bands : {false, true})
            for (const char* method : {"rt", "sw"})
                for (const Basis basis : {Basis::bilinear, Basis::constant})
                    for (const int radius : {0, 1}) { // the default (4: ray-traced maps) and the narrowest
                        SCOPED_TRACE(std::string(e.name) + " " + method + " " + basis_name(basis) + " radius " +
                                     std::to_string(radius) + (all_bands ? ", every band" : ", a few bands"));
                        RenderOptions o;
                        o.basis = basis;
                        o.depth = DepthSource::stored;
                        o.depth_vote_radius = radius;
                        const std::size_t node = std::size_t(42) * 36 * 4;
                        DecodedTileCache cache(stored(e.slab), all_bands ? e.slab.geometry.sample_bytes() : 12 * node,
                                               "test", 4);
                        TileDecodingRenderer cached(method, cache, o, pool);
                        const auto reference = make_renderer(method, whole, o, pool);
                        expect_the_same_renders(*reference, cached, cache, views, !all_bands);
                    }
    }
}

TEST(DecodedTileCache, AViewOfFewNodesDecodesPartOfTheSlabAndAReplayDecodesNothing) {
    WorkerPool pool(2);
    const CompressedSlab& c = encodings()[1].slab;
    const std::size_t all = c.geometry.sample_bytes();
    for (const char* method : {"rt", "sw"}) {
        DecodedTileCache cache(stored(c), all, "test", 4); // room for everything
        TileDecodingRenderer r(method, cache, {}, pool);
        const Camera close = Camera::look_at({-0.7, 0.6, 1.3}, {-0.5, 0.5, 0}, {0, 1, 0}, 8, 32, 32);
        Image image;
        const FrameStats first = r.render(close, image);
        EXPECT_GT(first.counters.get("decoded_tiles"), 0) << method;
        EXPECT_LT(cache.resident_bytes(), all / 2) << method << ": a close-up reads a few nodes' bands";
        const FrameStats again = r.render(close, image);
        EXPECT_EQ(again.counters.get("decoded_tiles"), 0) << method;
        EXPECT_EQ(again.counters.get("needed_tiles"), first.counters.get("needed_tiles")) << method;
    }
}

TEST(DecodedTileCache, SwContrastEqualsTheWholeDecodedOne) {
    WorkerPool pool(2);
    for (const Encoded& e : encodings()) {
        const Slab whole = decode_compressed_slab(e.slab, pool, e.name);
        const DecodedTileCache cache(stored(e.slab), 1 << 20, "test");
        EXPECT_EQ(cache.contrast(0).nodes, detail::node_contrast(whole)) << e.name;
        EXPECT_EQ(cache.contrast(0).uv_curvature, detail::slab_contrast(whole).uv_curvature) << e.name;
    }
}

TEST(DecodedTileCache, InconsistentPayloadsAreRefusedWithOneLine) {
    CompressedSlab past = encodings()[2].slab;
    past.indices[5] = std::uint16_t(past.codebook_size);
    CompressedSlab short_codebook = encodings()[2].slab;
    short_codebook.codebook.resize(short_codebook.codebook.size() - 1);
    CompressedSlab few_indices = encodings()[2].slab;
    few_indices.indices.pop_back();
    CompressedSlab few_blocks = encodings()[0].slab;
    few_blocks.s3tc_blocks.resize(few_blocks.s3tc_blocks.size() - 8);
    CompressedSlab bc3_as_bc1 = encodings()[1].slab;
    bc3_as_bc1.codec = Codec::bc1;
    const std::pair<const CompressedSlab*, const char*> cases[] = {{&past, "past the codebook"},
                                                                   {&short_codebook, "vq codebook"},
                                                                   {&few_indices, "vq indices"},
                                                                   {&few_blocks, "bc1 blocks"},
                                                                   {&bc3_as_bc1, "bc1 blocks"}};
    for (const auto& [slab, expected] : cases) {
        try {
            DecodedTileCache cache(stored(*slab), 1 << 20, "f.h5");
            ADD_FAILURE() << "accepted: " << expected;
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("f.h5: slab 0"), std::string::npos) << what;
            EXPECT_NE(what.find(expected), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    }
}

TEST(DecodedTileCache, ContainerOpensBehindACacheForRtAndSwAndWholeForGl) {
    WorkerPool pool(2);
    test::TempFolder dir;
    const std::string path = dir.file("bc1.h5");
    write_compressed_light_field(path, {encodings()[0].slab});
    const RenderableLightField tiles(path, "rt", DecodeMode::tiles, 1 << 20);
    ASSERT_NE(tiles.cache(), nullptr);
    const RenderableLightField whole(path, "rt", DecodeMode::whole, 1 << 20);
    EXPECT_EQ(whole.cache(), nullptr);
    const RenderableLightField gl(path, "gl", DecodeMode::tiles, 1 << 20);
    EXPECT_EQ(gl.cache(), nullptr) << "gl decodes whole";
    Image a, b;
    tiles.make_renderer("sw", {}, pool)->render(benchmark_camera(32, 32), a);
    whole.make_renderer("sw", {}, pool)->render(benchmark_camera(32, 32), b);
    EXPECT_TRUE(same_image(a, b));
    EXPECT_THROW(decode_mode_of("some"), Error);
}

TEST(DecodedTileCache, ALightFieldAboveTheMemoryLimitRendersFromItsCompressedForm) {
    WorkerPool pool(2);
    test::TempFolder dir;
    const std::string path = dir.file("bc1.h5");
    const CompressedSlab& c = encodings()[0].slab;
    write_compressed_light_field(path, {c});
    const std::uint64_t raw = c.geometry.sample_bytes(), payload = c.payload_bytes();
    ASSERT_LT(2 * payload, raw);
    // Between the payload and the raw samples: the cache's budget is what the payload leaves, and the frames are
    // those of the slab decoded whole.
    const std::uint64_t limit = (payload + raw) / 2;
    const RenderableLightField limited(path, "rt", DecodeMode::tiles, 64 << 20, 2, limit);
    ASSERT_NE(limited.cache(), nullptr);
    EXPECT_EQ(limited.cache()->budget_bytes(), limit - payload);
    const RenderableLightField whole(path, "rt", DecodeMode::whole, 64 << 20);
    for (const char* method : {"rt", "sw"}) {
        const auto a = limited.make_renderer(method, {}, pool);
        const auto b = whole.make_renderer(method, {}, pool);
        for (const Camera& view : moving_views()) {
            Image x, y;
            a->render(view, x);
            b->render(view, y);
            EXPECT_TRUE(same_image(x, y)) << method;
        }
    }
    // Decoded whole, or with the payload alone over the limit, it is refused: one line naming the file.
    for (const auto& [mode, method, limit_bytes, expected] :
         {std::tuple{DecodeMode::whole, "rt", limit, "more than the memory limit of"},
          std::tuple{DecodeMode::tiles, "gl", limit, "--decode tiles"},
          std::tuple{DecodeMode::tiles, "rt", payload, "leaves nothing of the memory limit"}}) {
        try {
            const RenderableLightField refused(path, method, mode, 64 << 20, 2, limit_bytes);
            ADD_FAILURE() << method << " rendered under a limit of " << limit_bytes << " bytes";
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(path + ": "), std::string::npos) << what;
            EXPECT_NE(what.find(expected), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    }
}

} // namespace
} // namespace lumigraph
