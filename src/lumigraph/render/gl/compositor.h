// SPDX-License-Identifier: MIT
// Software compositing of the pipes' partial images (paper 4.2.2): threads sum strips of the frame and resolve RGBA8.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/gl/gl_pipe.h"

#include <cstdint>
#include <vector>

namespace lumigraph::detail {

/// Sums `partials` (same size) pixel by pixel, each worker of `pool` its own strip of rows, and writes `out` (resized):
/// each pixel resolved by resolve_gl_pixel (sum_image.h). The partials hold multiples of 2^-12 (SumForm::q12), so the
/// sum is exact and independent of the number of pipes. Returns the covered pixels.
std::int64_t composite_partials(const std::vector<PartialImage>& partials, Rgba8 background, WorkerPool& pool,
                                Image& out);

/// The depth path's compositing: `film`'s covered pixels get surface_at's colour from the summed pairs (colour over
/// weight; where the vote was divided, blended towards the front pair's by its share, as shade_with_depth blends),
/// rounded as rt rounds; the others `background`. Returns the covered pixels.
std::int64_t composite_depth_partials(const std::vector<PartialImage>& partials, const DepthFilm& film,
                                      Rgba8 background, WorkerPool& pool, Image& out);

} // namespace lumigraph::detail
