// SPDX-License-Identifier: MIT
// The decode demand of a path (analysis/decode_rate.h) against what the decoded-tile cache really decodes along it,
// and the codecs' decode rates measured.
#include "lumigraph/analysis/decode_rate.h"
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/decoded/decoded_tile_cache.h"
#include "lumigraph/render/decoded/frame_bands.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"

#include <gtest/gtest.h>

namespace lumigraph {
namespace {

TEST(DecodeRate, ThePathsDemandIsWhatTheCacheDecodes) {
    WorkerPool pool(2);
    // 128 samples a row: the cache's bands are 32 rows here, not the 16 of 256-sample rows.
    const SlabGeometry g = benchmark_slab_geometry(8, 6, 128, 72);
    ASSERT_EQ(default_rows_per_band(g), 32);
    const LightField lf = synthesize_light_field(*make_scene("fruit"), {g}, pool, {});
    StoredLightField stored;
    stored.raw.emplace_back();
    stored.compressed.emplace_back(encode_bc1(lf.slab(0), {}, pool));
    DecodedTileCache cache(std::move(stored), std::size_t(1) << 30, "test");

    const std::vector<Camera> path{
        benchmark_camera(64, 64), Camera::look_at({0.4, -0.3, 2.6}, {0.1, 0.05, 0}, {0, 1, 0}, 40, 64, 48),
        benchmark_camera(64, 64), Camera::look_at({0.3, -0.2, 1.6}, {0.4, -0.3, 0}, {0, 1, 0}, 12, 40, 40)};
    const std::vector<double> predicted = rt_new_band_megatexels({g}, path, Basis::bilinear);
    ASSERT_EQ(predicted.size(), path.size());
    std::size_t resident = 0;
    for (std::size_t f = 0; f < path.size(); ++f) {
        const FrameDecode d = cache.make_resident(rt_frame_bands({g}, cache.layout(), path[f], Basis::bilinear), pool);
        const double decoded_mt = double(cache.resident_bytes() - resident) / sizeof(Rgba8) / 1e6;
        resident = cache.resident_bytes();
        EXPECT_EQ(d.evicted, 0) << "frame " << f;
        EXPECT_DOUBLE_EQ(predicted[f], decoded_mt) << "frame " << f;
    }
    EXPECT_GT(predicted[0], 0.0);
    EXPECT_LT(predicted[0], double(g.sample_count()) / 1e6) << "the paper's view reads part of the slab";
    EXPECT_EQ(predicted[2], 0.0) << "a view seen before decodes nothing";
}

TEST(DecodeRate, EveryCodecDecodes) {
    WorkerPool pool(2);
    const std::vector<CodecDecodeRate> rates = measure_decode_rates(pool, 1);
    ASSERT_EQ(rates.size(), 3u);
    EXPECT_EQ(rates[0].codec, "bc1");
    EXPECT_EQ(rates[1].codec, "bc3");
    EXPECT_EQ(rates[2].codec, "vq");
    for (const CodecDecodeRate& r : rates) EXPECT_GT(r.mtexels_per_s, 0) << r.codec;
}

} // namespace
} // namespace lumigraph
