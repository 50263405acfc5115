// SPDX-License-Identifier: MIT
// Contact sheets: images laid out in a grid on one opaque image, for side-by-side viewing.
#pragma once

#include "lumigraph/core/image.h"

#include <vector>

namespace lumigraph {

/// Lays `images` out row by row, `columns` per row, each in a cell of the largest width and height, `gap` pixels
/// apart on a `gap_colour` ground. The result is opaque (alpha 255): transparent pixels show as their RGB.
Image make_contact_sheet(const std::vector<Image>& images, int columns, int gap = 4,
                         Rgba8 gap_colour = {40, 40, 40, 255});

} // namespace lumigraph
