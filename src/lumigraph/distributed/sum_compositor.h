// SPDX-License-Identifier: MIT
// Sort-last compositing of fixed-point sum images across MPI ranks: a reduce-scatter of row bands (a ring, in place),
// each rank resolving its band, and a gather of the resolved bands to rank 0.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/render/sum_image.h"

#include <cstdint>
#include <vector>

namespace lumigraph {

class MpiWorld;

/// What one compositing cost on this rank.
struct CompositeTimes {
    double reduce_ms = 0;         ///< reduce-scatter of the row bands (the sums' bytes, about (N-1)/N of them moved)
    double resolve_ms = 0;        ///< resolving this rank's band to RGBA8
    double gather_ms = 0;         ///< gathering the resolved bands to rank 0
    std::int64_t covered = 0;     ///< rank 0: covered pixels of the whole image; others: of their band
    std::uint64_t bytes_sent = 0; ///< this rank's payload (reduce-scatter and gather)
};

/// Composites frame after frame in buffers it keeps: a frame's megabytes freshly allocated cost more in page faults
/// than the reduction itself (with MpiWorld's malloc thresholds, which keep MPI's and the frame's other buffers in the
/// heap: 123 ms before both, 3-5 ms after, for 1024^2 on 2 ranks). One frame at a time.
class SumCompositor {
  public:
    /// Collective over `world`: sums every rank's `sums` (the same form, planes and size on every rank, and the same
    /// coverage, which is not summed), rank r getting rows [h r / N, h (r + 1) / N) of
    /// the total, resolves each band (resolve_sum_rows) and gathers the bands into `out` on rank 0 (resized there;
    /// untouched elsewhere). Bit-identical to resolve_sums of the single-process total. The sums are summed in
    /// place: afterwards this rank's band holds the total, other rows partial sums. Throws lumigraph::Error if MPI
    /// reports a failure.
    CompositeTimes composite(const MpiWorld& world, SumImage& sums, Image& out);

  private:
    std::vector<std::uint32_t> m_band; ///< one band of another rank's partial sums, as received
    std::vector<Rgba8> m_pixels;
};

} // namespace lumigraph
