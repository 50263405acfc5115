// SPDX-License-Identifier: MIT
// Image quality metrics between two RGBA8 images of the same size: PSNR and SSIM over the RGB channels.
#pragma once

#include "lumigraph/core/image.h"

namespace lumigraph {

/// Peak signal-to-noise ratio in dB over R, G and B (alpha ignored), peak 255: 10 log10(255^2 / MSE), the MSE taken
/// over every pixel and channel. Identical images give +infinity. Throws lumigraph::Error if the sizes differ or the
/// images are empty.
double psnr(const Image& a, const Image& b);

/// Mean structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) over R, G and B (alpha ignored): an 11x11
/// Gaussian window with sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255, evaluated at every pixel of each channel and
/// averaged over pixels and channels. In [-1, 1]; 1 for identical images.
/// Edges: near the border the window is truncated to the pixels inside the image and renormalised to sum 1, so every
/// pixel is counted and images smaller than the window work (Wang's reference code instead drops a 5-pixel border).
/// Throws lumigraph::Error if the sizes differ or the images are empty.
double ssim(const Image& a, const Image& b);

} // namespace lumigraph
