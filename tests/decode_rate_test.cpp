// SPDX-License-Identifier: MIT
// The decode demand of a path (analysis/decode_rate.h) against exact cases, and the codecs' decode rates measured.
#include "lumigraph/analysis/decode_rate.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lumigraph {
namespace {

TEST(DecodeRate, ANewViewDecodesBandsAndTheSameViewAgainNone) {
    const std::vector<SlabGeometry> slabs{benchmark_slab_geometry(8, 8, 64, 64)};
    const Camera paper = benchmark_camera(64, 64);
    const std::vector<double> mt = rt_new_band_megatexels(slabs, {paper, paper}, Basis::bilinear);
    ASSERT_EQ(mt.size(), 2u);
    // The paper's view sees the middle of the ST plane: bands of the nodes whose supports meet it are new in the first
    // frame (whole bands of 16 rows of 64), none in the second.
    const double node_mt = double(slabs[0].node_pixels()) / 1e6;
    EXPECT_GT(mt[0], 0.0);
    EXPECT_LT(mt[0], 64 * node_mt);
    const double band_mt = 16 * 64 / 1e6;
    EXPECT_NEAR(mt[0] / band_mt, std::round(mt[0] / band_mt), 1e-9) << "whole bands";
    EXPECT_EQ(mt[1], 0.0);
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
