// SPDX-License-Identifier: MIT
// Depth maps estimated from a light field itself: a plane sweep over photo-consistency between each ST node and its
// neighbours on the grid.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"

#include <functional>
#include <string>

namespace lumigraph {

struct PlaneSweepOptions {
    /// Disparity range swept, in UV samples between neighbouring nodes along s (positive: nearer the nodes than
    /// the UV plane), and its step.
    double min_disparity = -4, max_disparity = 4, step = 0.25;
    int window = 7; ///< side of the square window the matching cost is summed over (odd, 1..31)
    /// 1: each node matches its grid neighbours; 2: also the node beyond each (twice the baseline), each direction's
    /// cost the mean of its two (HCI's centre view BadPix(0.07) 26 % -> 14 %), twice the time.
    int baselines = 1;
    /// 0: each sample's cost is its own window's; 1 <= r <= window / 2: the least window mean over the windows within
    /// r samples (shiftable windows: every one still holds the sample; 2 (2r + 1) comparisons a sample and plane), so a
    /// window that straddles a depth edge does not decide the samples beside it. Sharper edges where the images are
    /// clean (HCI backgammon held-out, window 3: 35.58 -> 35.90 dB), worse where they are noisy (Lego Knights, window
    /// 3: 34.74 -> 33.37 dB): off by default.
    int shift_radius = 0;
    /// 0: a sample's cost is its whole difference; T > 0: at most T (8-bit levels summed over RGB) before the window
    /// sums it (truncated absolute differences), so a sample that one view sees occluded or in a highlight cannot
    /// outvote the window's others. Clean images gain (HCI backgammon held-out, window 3: 35.58 -> 36.32 dB at
    /// T = 30, the centre view's MSE x100 6.73 -> 2.62), noisy ones lose (Lego Knights, window 7: 34.77 -> 34.48):
    /// off by default.
    double truncation = 0;
};

/// The options as a user reads them ("disparity -4 .. 4 step 0.25, window 7", then what differs from the defaults).
std::string describe(const PlaneSweepOptions& options);

/// Why a plane sweep: a light field's nodes are a regular grid of rectified views, so each candidate depth moves a
/// neighbour's whole node image by one constant sub-sample shift (the line from node N through the point at depth z of
/// N's ray through UV point p meets the UV plane at p + z/(st_z - z) (N - M) as seen from node M). One bilinear shift
/// per node pair and plane, then windowed costs and a winner-take-all, parallel over nodes. Against occlusion each
/// node sums per sample the costs of all its neighbours but the worst (a neighbour that sees the point occluded
/// disagrees, the other side does not), never dropping an axis's only neighbour, so a texture that varies along one
/// axis only decides the depth through that axis. The chosen disparity is refined by a parabola through its
/// neighbours' costs.
///
/// Returns the depth map of every slab of `light_field` (slab-space z per sample, Slab::depth's layout), computed on
/// `pool` node by node; `progress(fraction)` is called from the calling thread. Stops early (returning what it has)
/// when interrupt_requested(), which the caller then still sees. Throws lumigraph::Error on options out of range.
std::vector<std::vector<float>> estimate_depth_plane_sweep(const LightField& light_field,
                                                           const PlaneSweepOptions& options, WorkerPool& pool,
                                                           const std::function<void(double fraction)>& progress = {});

/// `light_field` with the estimated depth attached to each slab (samples shared, not copied).
LightField with_estimated_depth(const LightField& light_field, const PlaneSweepOptions& options, WorkerPool& pool,
                                const std::function<void(double fraction)>& progress = {});

} // namespace lumigraph
