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

// Filters `in` (w x h) with the truncated, renormalised 1D Gaussian along x (step 1) or y (step w).
void gaussian_pass(const std::vector<double>& in, std::vector<double>& out, int w, int h, bool along_x,
                   const std::array<double, 2 * window_radius + 1>& kernel) {
    const int n = along_x ? w : h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int pos = along_x ? x : y;
            double sum = 0, weight = 0;
            for (int d = -window_radius; d <= window_radius; ++d) {
                const int q = pos + d;
                if (q < 0 || q >= n) continue;
                const double k = kernel[std::size_t(d + window_radius)];
                sum += k * in[along_x ? std::size_t(y) * w + q : std::size_t(q) * w + x];
                weight += k;
            }
            out[std::size_t(y) * w + x] = sum / weight;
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

    // Per channel: local means of x, y, x^2, y^2, xy, then the SSIM map.
    std::vector<double> fields[5], tmp(n);
    for (auto& f : fields) f.resize(n);
    double total = 0;
    for (int c = 0; c < 3; ++c) {
        for (std::size_t i = 0; i < n; ++i) {
            const double x = channel(a.data()[i], c), y = channel(b.data()[i], c);
            fields[0][i] = x;
            fields[1][i] = y;
            fields[2][i] = x * x;
            fields[3][i] = y * y;
            fields[4][i] = x * y;
        }
        for (auto& f : fields) {
            gaussian_pass(f, tmp, w, h, true, kernel);
            gaussian_pass(tmp, f, w, h, false, kernel);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const double mx = fields[0][i], my = fields[1][i];
            const double vx = fields[2][i] - mx * mx, vy = fields[3][i] - my * my, cov = fields[4][i] - mx * my;
            total += ((2 * mx * my + c1) * (2 * cov + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
        }
    }
    return total / double(3 * n);
}

} // namespace lumigraph
