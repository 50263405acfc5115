// SPDX-License-Identifier: MIT
// Hilbert curve over a 2D grid: the order in which pipes are dealt ST nodes (paper 4.2).
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace lumigraph {

/// Position along the Hilbert curve of cell (x, y) in a side x side grid, side a power of two.
inline std::uint64_t hilbert_index(std::uint32_t side, std::uint32_t x, std::uint32_t y) {
    std::uint64_t d = 0;
    for (std::uint32_t s = side / 2; s > 0; s /= 2) {
        const std::uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
        d += std::uint64_t(s) * s * ((3u * rx) ^ ry);
        // Rotate the quadrant so the sub-curve starts and ends where the parent curve expects.
        if (ry == 0) {
            if (rx == 1) {
                x = side - 1 - x;
                y = side - 1 - y;
            }
            std::swap(x, y);
        }
    }
    return d;
}

/// Rank along the Hilbert curve of every node of an nx x ny grid, indexed [y * nx + x]: 0 .. nx*ny-1.
inline std::vector<int> hilbert_ranks(int nx, int ny) {
    std::uint32_t side = 1;
    while (side < std::uint32_t(std::max(nx, ny))) side *= 2;
    std::vector<std::uint64_t> key(std::size_t(nx) * ny);
    for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x)
            key[std::size_t(y) * nx + x] = hilbert_index(side, std::uint32_t(x), std::uint32_t(y));
    std::vector<int> order(key.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    std::vector<int> rank(key.size());
    for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = int(r);
    return rank;
}

} // namespace lumigraph
