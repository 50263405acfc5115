// SPDX-License-Identifier: MIT
// The focus distance of a parallel-axis camera grid chosen from its images: the plane on which the median shift
// between neighbouring views vanishes.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/parallel/worker_pool.h"

#include <string>
#include <vector>

namespace lumigraph {

/// Two neighbouring views of a parallel-axis grid: b's camera lies `baseline` (slab units, > 0) from a's along the
/// images' +x (along_y false) or +y (row 0 at the bottom). Both images have the same size.
struct NeighbourViews {
    const Image* a = nullptr;
    const Image* b = nullptr;
    bool along_y = false;
    double baseline = 0;
};

/// The global shift delta in [0, max_shift] pixels that best aligns the pair, b(x - delta) ~ a(x) along the axis
/// (content moves against the camera): the minimum of the mean absolute difference of grey (R + G + B) / 3 between
/// a(x + delta / 2) and b(x - delta / 2), both interpolated linearly (so both are blurred alike, which keeps the
/// minimum off whole pixels), over a window both images cover for every delta (on at most ~64K pixels: every n-th
/// line across the axis). Whole pixels first, then four refinements around the best by 1/4, 1/16, 1/64, 1/256 px.
double neighbour_shift(const Image& a, const Image& b, bool along_y, int max_shift);

/// The reference plane distance D on which the median shift between the `pairs` vanishes: a point at distance Z
/// from the camera plane moves f * baseline / Z pixels between neighbours, f = width / (2 tan_half_fov) pixels,
/// so D = f / median(delta / baseline) over the pairs (neighbour_shift with max_shift = a quarter of the shorter
/// image side), run in parallel on `pool`. Throws lumigraph::Error naming `description` and focus_distance if the
/// median shift is below 1/64 pixel (the views agree already: a scene at infinity, or no texture).
double estimate_focus_distance(const std::vector<NeighbourViews>& pairs, double tan_half_fov, WorkerPool& pool,
                               const std::string& description);

} // namespace lumigraph
