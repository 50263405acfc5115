// SPDX-License-Identifier: MIT
// PSNR and SSIM against hand-computed values (known MSE, constant images, identity, symmetry, noise) and SSIM against
// its definition.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace lumigraph;

namespace {

Image constant_image(int w, int h, Rgba8 c) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.at(x, y) = c;
    return image;
}

Image textured_image(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.at(x, y) = {std::uint8_t(128 + 100 * std::sin(x * 0.3)), std::uint8_t(128 + 90 * std::cos(y * 0.2)),
                              std::uint8_t((x * y) % 256), 255};
    return image;
}

Image with_noise(const Image& image, int amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> d(-amplitude, amplitude);
    Image out = image;
    const auto add = [&](std::uint8_t v) { return std::uint8_t(std::clamp(int(v) + d(rng), 0, 255)); };
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            Rgba8& p = out.at(x, y);
            p = {add(p.r), add(p.g), add(p.b), p.a};
        }
    return out;
}

} // namespace

TEST(Psnr, KnownMseGivesKnownPsnr) {
    // Every channel off by 10: MSE = 100, PSNR = 10 log10(255^2 / 100).
    const Image a = constant_image(8, 5, {100, 100, 100, 255});
    const Image b = constant_image(8, 5, {110, 90, 110, 0});
    EXPECT_NEAR(psnr(a, b), 28.130803608679106, 1e-12);
    // Only red off by 10: MSE = 100 / 3.
    const Image c = constant_image(8, 5, {110, 100, 100, 255});
    EXPECT_NEAR(psnr(a, c), 32.90201615587573, 1e-12);
    // One pixel of 40 off by 255 in one channel: MSE = 255^2 / 120, PSNR = 10 log10(120).
    Image d = a;
    d.at(3, 2).g = 100 + 155;
    Image e = a;
    e.at(3, 2).g = 100 - 100;
    EXPECT_NEAR(psnr(d, e), 10 * std::log10(120.0), 1e-12);
}

TEST(Psnr, IdenticalImagesAreInfiniteAndAlphaIsIgnored) {
    const Image a = textured_image(16, 16);
    Image b = a;
    b.at(0, 0).a = 7;
    EXPECT_TRUE(std::isinf(psnr(a, b)));
    EXPECT_GT(psnr(a, b), 0);
}

TEST(Metrics, SizeMismatchAndEmptyImagesThrow) {
    EXPECT_THROW(psnr(Image(4, 4), Image(4, 5)), Error);
    EXPECT_THROW(ssim(Image(4, 4), Image(5, 4)), Error);
    EXPECT_THROW(psnr(Image(), Image()), Error);
    EXPECT_THROW(ssim(Image(), Image()), Error);
}

TEST(Ssim, IdenticalImagesGiveOne) {
    const Image a = textured_image(40, 30);
    EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
    const Image tiny = textured_image(3, 2); // smaller than the window
    EXPECT_DOUBLE_EQ(ssim(tiny, tiny), 1.0);
}

TEST(Ssim, ConstantImagesFollowTheLuminanceTerm) {
    // Zero variance everywhere: SSIM = (2 mx my + C1) / (mx^2 + my^2 + C1), C1 = (0.01 * 255)^2.
    const Image a = constant_image(20, 20, {100, 100, 100, 255});
    const Image b = constant_image(20, 20, {110, 110, 110, 255});
    EXPECT_NEAR(ssim(a, b), (22000 + 6.5025) / (22100 + 6.5025), 1e-12);
}

TEST(Ssim, SymmetricAndDecreasesWithNoise) {
    const Image a = textured_image(64, 48);
    const Image light = with_noise(a, 5, 1), heavy = with_noise(a, 40, 2);
    EXPECT_DOUBLE_EQ(ssim(a, light), ssim(light, a));
    EXPECT_DOUBLE_EQ(ssim(a, heavy), ssim(heavy, a));
    EXPECT_LT(ssim(a, light), 1.0);
    EXPECT_LT(ssim(a, heavy), ssim(a, light));
    EXPECT_GT(ssim(a, heavy), -1.0);
    EXPECT_LT(psnr(a, heavy), psnr(a, light));
}

namespace {

/// SSIM written straight from its definition: per pixel, the 11x11 Gaussian window (sigma 1.5) cut to the image
/// and renormalised, over R, G and B; no separable passes, no row ring.
double ssim_by_definition(const Image& a, const Image& b) {
    const int w = a.width(), h = a.height();
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    double total = 0;
    for (int c = 0; c < 3; ++c)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double m[5] = {}, weight = 0;
                for (int dy = -5; dy <= 5; ++dy)
                    for (int dx = -5; dx <= 5; ++dx) {
                        if (x + dx < 0 || x + dx >= w || y + dy < 0 || y + dy >= h) continue;
                        const double k = std::exp(-double(dx * dx + dy * dy) / (2 * 1.5 * 1.5));
                        const Rgba8 pa = a.at(x + dx, y + dy), pb = b.at(x + dx, y + dy);
                        const double u = c == 0 ? pa.r : c == 1 ? pa.g : pa.b;
                        const double v = c == 0 ? pb.r : c == 1 ? pb.g : pb.b;
                        m[0] += k * u, m[1] += k * v, m[2] += k * u * u, m[3] += k * v * v, m[4] += k * u * v;
                        weight += k;
                    }
                for (double& v : m) v /= weight;
                const double vx = m[2] - m[0] * m[0], vy = m[3] - m[1] * m[1], cov = m[4] - m[0] * m[1];
                total +=
                    ((2 * m[0] * m[1] + c1) * (2 * cov + c2)) / ((m[0] * m[0] + m[1] * m[1] + c1) * (vx + vy + c2));
            }
    return total / (3.0 * w * h);
}

} // namespace

// The row-streaming implementation (memory O(width)) against the definition, on sizes below, at and above the
// window's 11 rows and columns.
TEST(Ssim, MatchesItsDefinitionOnEveryShape) {
    for (const auto& [w, h] : {std::pair{1, 1}, {3, 17}, {11, 11}, {12, 40}, {57, 23}, {64, 5}}) {
        const Image a = textured_image(w, h), b = with_noise(a, 30, unsigned(w * 100 + h));
        EXPECT_NEAR(ssim(a, b), ssim_by_definition(a, b), 1e-12) << w << "x" << h;
        EXPECT_NEAR(ssim(a, a), 1.0, 1e-15) << w << "x" << h;
    }
}
