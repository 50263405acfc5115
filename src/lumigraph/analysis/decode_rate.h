// SPDX-License-Identifier: MIT
// The paper's question (section 6) in numbers: how fast each codec decodes on this machine, and how many texels a
// camera path makes the renderers decode per frame.
#pragma once

#include "lumigraph/compress/compressed_slab.h"
#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/parallel/worker_pool.h"

#include <string>
#include <vector>

namespace lumigraph {

struct CodecDecodeRate {
    std::string codec;        ///< "bc1", "bc3", "vq"
    double mtexels_per_s = 0; ///< median over the repeats
};

/// Decode throughput of bc1, bc3 and vq (2x2x2x2, 1024 words) on `pool`: a synthesized 16x16x128x128 slab encoded
/// once per codec, then all its node images decoded band by band (the decoded-tile cache's bands,
/// default_rows_per_band) in parallel, `repeats` times; Mtexel/s of the median run.
std::vector<CodecDecodeRate> measure_decode_rates(WorkerPool& pool, int repeats = 5);

/// Megatexels per frame that rt's decoded-tile cache decodes along `cameras` with room for every band: the bands a
/// frame reads that no earlier frame read (a lower bound on any budget's decoding).
std::vector<double> rt_new_band_megatexels(const std::vector<SlabGeometry>& slabs, const std::vector<Camera>& cameras,
                                           Basis basis);

} // namespace lumigraph
