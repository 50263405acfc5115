// SPDX-License-Identifier: MIT
#include "lumigraph/compress/sample_error.h"

#include "lumigraph/core/error.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace lumigraph {

double SampleError::rgb_psnr_db() const {
    return rgb_mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / rgb_mse);
}

SampleError sample_error(const Slab& a, const Slab& b) {
    LUMIGRAPH_CHECK(a.geometry() == b.geometry());
    const std::size_t n = a.geometry().sample_count();
    const Rgba8* x = a.samples();
    const Rgba8* y = b.samples();
    SampleError e;
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const int dr = x[i].r - y[i].r, dg = x[i].g - y[i].g, db = x[i].b - y[i].b, da = x[i].a - y[i].a;
        sum += std::uint64_t(dr * dr + dg * dg + db * db);
        for (int d : {dr, dg, db, da}) e.max_difference = std::max(e.max_difference, std::abs(d));
    }
    e.rgb_mse = double(sum) / (3.0 * double(n));
    return e;
}

} // namespace lumigraph
