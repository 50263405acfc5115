// SPDX-License-Identifier: MIT
// PNG files: exact round trip, row orientation checked with libpng directly, errors that name the file.
#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/png_file.h"
#include "support/errors.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

Image gradient_image(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.at(x, y) = {std::uint8_t(x * 7), std::uint8_t(y * 11), std::uint8_t((x + y) * 3),
                              std::uint8_t(200 + x % 50)};
    return image;
}

// Incompressible: deflate falls back to stored blocks, which the fast encoding must frame as well.
Image noise_image(int w, int h) {
    Image image(w, h);
    std::uint32_t state = 12345;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            state = state * 1664525u + 1013904223u;
            image.at(x, y) = {std::uint8_t(state >> 24), std::uint8_t(state >> 16), std::uint8_t(state >> 8),
                              std::uint8_t(state)};
        }
    return image;
}

class PngEncodings : public ::testing::TestWithParam<PngEncoding> {};

std::string encoding_name(const ::testing::TestParamInfo<PngEncoding>& param) {
    return param.param == PngEncoding::fast ? "fast" : "small";
}

} // namespace

INSTANTIATE_TEST_SUITE_P(BothEncodings, PngEncodings, ::testing::Values(PngEncoding::small, PngEncoding::fast),
                         encoding_name);

TEST_P(PngEncodings, RoundTripIsExact) {
    const TempFolder f;
    const std::string path = f.file("round_trip.png");
    for (const Image& image : {gradient_image(37, 23), gradient_image(1, 1), gradient_image(1, 9),
                               gradient_image(300, 1), noise_image(61, 47)}) {
        write_png(path, image, GetParam());
        EXPECT_EQ(read_png(path), image) << image.width() << "x" << image.height();
        EXPECT_EQ(read_image(path), image) << image.width() << "x" << image.height();
    }
}

TEST_P(PngEncodings, FileFirstRowIsTheImageTopRow) {
    const TempFolder f;
    const std::string path = f.file("orientation.png");
    const Image image = gradient_image(5, 4);
    write_png(path, image, GetParam());
    // Decode with libpng directly, top-down as the file stores it.
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str()));
    png.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
    ASSERT_TRUE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr));
    ASSERT_EQ(png.width, 5u);
    ASSERT_EQ(png.height, 4u);
    for (int file_row = 0; file_row < 4; ++file_row)
        for (int x = 0; x < 5; ++x) {
            const Rgba8 expected = image.at(x, 3 - file_row);
            const std::uint8_t* p = pixels.data() + (file_row * 5 + x) * 4;
            EXPECT_EQ(Rgba8({p[0], p[1], p[2], p[3]}), expected) << "file row " << file_row << " x " << x;
        }
}

TEST(PngFile, MissingFileNamesTheFile) {
    const TempFolder f;
    const std::string path = f.file("does_not_exist.png");
    expect_error_naming(path, [&] { read_png(path); });
    expect_error_naming(path, [&] { read_image(path); });
}

TEST(PngFile, NotAPngNamesTheFile) {
    const TempFolder f;
    const std::string path = f.file("not_a.png");
    write_bytes(path, "hello, this is plain text, not an image");
    expect_error_naming(path, [&] { read_png(path); });
    expect_error_naming(path, [&] { read_image(path); });
    write_bytes(path, "");
    expect_error_naming(path, [&] { read_png(path); });
}

TEST(PngFile, TruncatedAndCorruptFilesGiveErrors) {
    const TempFolder f;
    const std::string good = f.file("good.png"), bad = f.file("bad.png");
    write_png(good, gradient_image(64, 64));
    const std::string bytes = read_bytes(good);
    for (std::size_t keep : {std::size_t(8), std::size_t(20), std::size_t(40), bytes.size() / 2, bytes.size() - 13}) {
        write_bytes(bad, bytes.substr(0, keep));
        expect_error_naming(bad, [&] { read_png(bad); });
    }
    // Flip bytes inside the image data: the CRC check must catch it.
    std::string corrupt = bytes;
    for (std::size_t i = 60; i < 80 && i < corrupt.size(); ++i) corrupt[i] = char(corrupt[i] ^ 0x5a);
    write_bytes(bad, corrupt);
    expect_error_naming(bad, [&] { read_png(bad); });
}

TEST(PngFile, WriteIsAtomicAndRejectsEmptyImages) {
    const TempFolder f;
    const std::string path = f.file("empty.png");
    EXPECT_THROW(write_png(path, Image()), Error);
    EXPECT_FALSE(std::filesystem::exists(path));
    expect_error_naming("/nonexistent_dir/x.png", [&] { write_png("/nonexistent_dir/x.png", gradient_image(2, 2)); });
}
