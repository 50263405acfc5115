// SPDX-License-Identifier: MIT
// PSNR and SSIM; SSIM's Gaussian moments come from separable, border-renormalised filtering in double precision.
#include "lumigraph/analysis/image_metrics.h"

#include "lumigraph/core/error.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace lumigraph {
namespace {

void check_same_size(const Image& a, const Image& b, const char* metric) {
    if (a.width() != b.width() || a.height() != b.height())
        fail("{}: image sizes differ ({}x{} vs {}x{})", metric, a.width(), a.height(), b.width(), b.height());
    if (a.empty()) fail("{}: images are empty", metric);
}

std::uint8_t channel(const Rgba8& p, int c) {
    return c == 0 ? p.r : c == 1 ? p.g : p.b;
}

constexpr int window_radius = 5; // 11x11 window
constexpr double window_sigma = 1.5;

using Kernel = std::array<double, 2 * window_radius + 1>;
constexpr int window_rows = 2 * window_radius + 1;

/// The five moments SSIM filters, of channel c of pixel pair (pa, pb): x, y, x^2, y^2, xy.
std::array<double, 5> moments(const Rgba8& pa, const Rgba8& pb, int c) {
    const double x = channel(pa, c), y = channel(pb, c);
    return {x, y, x * x, y * y, x * y};
}

/// Row y of the five moments of channel c filtered along x with the truncated, renormalised Gaussian, into
/// `out[field * w + x]`.
void filter_row(const Image& a, const Image& b, int c, int y, const Kernel& kernel, double* out) {
    const int w = a.width();
    const Rgba8 *ra = a.row(y), *rb = b.row(y);
    for (int x = 0; x < w; ++x) {
        std::array<double, 5> sum{};
        double weight = 0;
        for (int d = -window_radius; d <= window_radius; ++d) {
            const int q = x + d;
            if (q < 0 || q >= w) continue;
            const double k = kernel[std::size_t(d + window_radius)];
            const std::array<double, 5> m = moments(ra[q], rb[q], c);
            for (int f = 0; f < 5; ++f) sum[f] += k * m[f];
            weight += k;
        }
        for (int f = 0; f < 5; ++f) out[std::size_t(f) * w + x] = sum[f] / weight;
    }
}

} // namespace

double psnr(const Image& a, const Image& b) {
    check_same_size(a, b, "psnr");
    const std::size_t n = std::size_t(a.width()) * a.height();
    std::uint64_t squared = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const int d = int(channel(a.data()[i], c)) - int(channel(b.data()[i], c));
            squared += std::uint64_t(d * d);
        }
    if (squared == 0) return std::numeric_limits<double>::infinity();
    const double mse = double(squared) / double(3 * n);
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

double ssim(const Image& a, const Image& b) {
    check_same_size(a, b, "ssim");
    const int w = a.width(), h = a.height();
    const std::size_t n = std::size_t(w) * h;
    std::array<double, 2 * window_radius + 1> kernel{};
    for (int d = -window_radius; d <= window_radius; ++d)
        kernel[std::size_t(d + window_radius)] = std::exp(-double(d * d) / (2 * window_sigma * window_sigma));
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);

    // Per channel and output row: the local means of x, y, x^2, y^2, xy (rows filtered along x, kept in a ring of
    // the 11 rows the vertical window needs, then filtered along y), then the SSIM map's row. Memory is O(width):
    // two 8192^2 images used to need 3 GiB of full-size moment planes.
    std::vector<double> ring(std::size_t(window_rows) * 5 * w), column(5 * std::size_t(w));
    const auto ring_row = [&](int y) { return ring.data() + std::size_t(y % window_rows) * 5 * w; };
    double total = 0;
    for (int c = 0; c < 3; ++c) {
        int filtered = 0; // rows [0, filtered) have been filtered along x (the last 11 are in the ring)
        for (int y = 0; y < h; ++y) {
            for (; filtered < std::min(h, y + window_radius + 1); ++filtered)
                filter_row(a, b, c, filtered, kernel, ring_row(filtered));
            for (int x = 0; x < 5 * w; ++x) {
                double sum = 0, weight = 0;
                for (int d = -window_radius; d <= window_radius; ++d) {
                    const int q = y + d;
                    if (q < 0 || q >= h) continue;
                    const double k = kernel[std::size_t(d + window_radius)];
                    sum += k * ring_row(q)[x];
                    weight += k;
                }
                column[std::size_t(x)] = sum / weight;
            }
            for (int x = 0; x < w; ++x) {
                const double mx = column[std::size_t(x)], my = column[std::size_t(w) + x];
                const double vx = column[2 * std::size_t(w) + x] - mx * mx,
                             vy = column[3 * std::size_t(w) + x] - my * my,
                             cov = column[4 * std::size_t(w) + x] - mx * my;
                total += ((2 * mx * my + c1) * (2 * cov + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
            }
        }
    }
    return total / double(3 * n);
}

} // namespace lumigraph
