// SPDX-License-Identifier: MIT
// PSNR and SSIM against hand-computed values: known MSE, constant images, identity, symmetry, noise.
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
