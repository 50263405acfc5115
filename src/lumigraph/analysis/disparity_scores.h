// SPDX-License-Identifier: MIT
// Depth estimates scored as the HCI 4D light field benchmark scores them (Honauer et al., ACCV 2016): the centre
// view's disparity against the benchmark's ground truth, MSE x 100 and BadPix(0.07), a 15-pixel border ignored.
#pragma once

#include "lumigraph/io/import/hci_import.h"
#include "lumigraph/io/import/pfm_file.h"
#include "lumigraph/lightfield/slab.h"

#include <cstddef>
#include <string>

namespace lumigraph {

/// The benchmark's defaults.
inline constexpr int hci_border_pixels = 15;
inline constexpr double hci_badpix_threshold = 0.07;

struct DisparityScores {
    double mse_x100 = 0;       ///< 100 x the mean squared disparity error over the scored pixels with an estimate
    double badpix_percent = 0; ///< percentage of scored pixels off by more than the threshold (or without estimate)
    std::size_t pixels = 0;    ///< pixels scored: inside the border, with a finite ground truth
    std::size_t unknown = 0;   ///< of those, where the estimate is not finite (bad, and left out of the MSE)
};

/// Scores `estimate` against `truth` (same size, disparities in pixels between adjacent views). Throws
/// lumigraph::Error if the sizes differ or the border leaves no pixel.
DisparityScores score_disparity(const FloatImage& estimate, const FloatImage& truth, int border = hci_border_pixels,
                                double threshold = hci_badpix_threshold);

/// Throws lumigraph::Error naming `source` unless `g` is the slab the HCI importer makes of `p`'s camera grid and
/// image size, with odd camera counts (a centre camera).
void check_hci_slab(const SlabGeometry& g, const HciParameters& p, const std::string& source);

/// The depth map of the centre node of an imported HCI slab (Cam040 of 9x9) as the benchmark's disparities
/// (hci_disparity_of_z), NaN where the depth is unknown; row 0 the bottom, as the ground truth's PFM. Throws
/// lumigraph::Error naming `source` if the slab has no depth maps or fails check_hci_slab.
FloatImage hci_centre_disparity(const Slab& slab, const HciParameters& p, const std::string& source);

} // namespace lumigraph
