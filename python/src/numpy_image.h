// SPDX-License-Identifier: MIT
// Images between the library (y up: row 0 is the bottom) and numpy ((height, width, 4) uint8, row 0 the top).
#pragma once

#include "lumigraph/core/image.h"

#include <pybind11/numpy.h>

#include <string>

namespace lumigraph::python {

/// A new (height, width, 4) uint8 array of `image`, rows flipped so that row 0 is the top.
pybind11::array_t<std::uint8_t> image_to_array(const Image& image);

/// Copies `image` flipped into `out`, a C-contiguous (height, width, 4) uint8 buffer. No Python calls: safe
/// without the GIL.
void copy_image_flipped(const Image& image, std::uint8_t* out);

/// An Image of a (height, width, 4) or (height, width, 3) uint8 array (row 0 the top; RGB gets alpha 255). Throws
/// lumigraph::Error naming `what` for any other shape or type.
Image array_to_image(const pybind11::handle& array, const std::string& what);

} // namespace lumigraph::python
