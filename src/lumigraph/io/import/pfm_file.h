// SPDX-License-Identifier: MIT
// Portable float maps (PFM), as the HCI benchmark stores ground-truth disparity.
#pragma once

#include <string>
#include <vector>

namespace lumigraph {

/// A one-channel float image, row 0 the bottom (as PFM stores it and as lumigraph::Image is).
struct FloatImage {
    int width = 0, height = 0;
    std::vector<float> values; ///< width * height, row-major, bottom row first
    float at(int x, int y) const { return values[std::size_t(y) * width + x]; }
};

/// Reads "Pf" (grey) or "PF" (colour: the first channel) of either byte order. Throws lumigraph::Error naming the
/// file if it is missing, malformed or truncated.
FloatImage read_pfm(const std::string& path);

} // namespace lumigraph
