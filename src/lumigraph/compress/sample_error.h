// SPDX-License-Identifier: MIT
// How far decoded samples are from the originals: the largest channel difference and the PSNR over R, G, B.
#pragma once

#include "lumigraph/lightfield/slab.h"

namespace lumigraph {

struct SampleError {
    int max_difference = 0;     ///< largest |a - b| over every channel (alpha included)
    double rgb_mse = 0;         ///< mean squared R, G, B difference
    double rgb_psnr_db() const; ///< 10 log10(255^2 / mse); infinite where equal
};

/// Compares two slabs of the same geometry sample by sample.
SampleError sample_error(const Slab& a, const Slab& b);

} // namespace lumigraph
