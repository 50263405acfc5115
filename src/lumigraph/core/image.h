// SPDX-License-Identifier: MIT
// RGBA8 images in film space: pixel (x, y) with y up, so row 0 is the bottom row (files flip it on write). Pixels
// are stored cache-line aligned, so that kernels can stream whole lines.
#pragma once

#include "lumigraph/core/cache_aligned.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumigraph {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    bool operator==(const Rgba8&) const = default;
};

/// `c` as the little-endian word the SIMD kernels store (R in the low byte).
inline std::uint32_t pack_rgba(Rgba8 c) {
    return c.r | (c.g << 8) | (c.b << 16) | (std::uint32_t(c.a) << 24);
}

class Image {
  public:
    Image() = default;
    Image(int width, int height) : m_width(width), m_height(height), m_pixels(std::size_t(width) * height) {}

    int width() const { return m_width; }
    int height() const { return m_height; }
    bool empty() const { return m_pixels.empty(); }
    /// Pixel (x, y), y up (row 0 is the bottom of the picture).
    Rgba8& at(int x, int y) { return m_pixels[std::size_t(y) * m_width + x]; }
    const Rgba8& at(int x, int y) const { return m_pixels[std::size_t(y) * m_width + x]; }
    Rgba8* row(int y) { return m_pixels.data() + std::size_t(y) * m_width; }
    const Rgba8* row(int y) const { return m_pixels.data() + std::size_t(y) * m_width; }
    Rgba8* data() { return m_pixels.data(); }
    const Rgba8* data() const { return m_pixels.data(); }
    bool operator==(const Image& o) const = default;

  private:
    int m_width = 0;
    int m_height = 0;
    std::vector<Rgba8, CacheAlignedAllocator<Rgba8>> m_pixels; ///< rows start on cache lines when width % 16 == 0
};

static_assert(sizeof(Rgba8) == 4);

} // namespace lumigraph
