// SPDX-License-Identifier: MIT
// PngWriteQueue: every pushed image is on disk, pixel for pixel, in either encoding and with any number of writers;
// a failed write is rethrown by finish() and the next push(); the destructor writes what was pushed.
#include "support/temp_folder.h"

#include "lumigraph/core/error.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/io/png_write_queue.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

Image numbered_image(int n) {
    Image image(37 + n, 19);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.at(x, y) = {std::uint8_t(x * 7 + n), std::uint8_t(y * 13), std::uint8_t(n), std::uint8_t(255 - x)};
    return image;
}

bool same_pixels(const Image& a, const Image& b) {
    if (a.width() != b.width() || a.height() != b.height()) return false;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            if (p.r != q.r || p.g != q.g || p.b != q.b || p.a != q.a) return false;
        }
    return true;
}

std::string frame_name(const TempFolder& dir, int n) {
    return dir.file("frame_" + std::to_string(n) + ".png");
}

} // namespace

TEST(PngWriteQueue, EveryPushedImageIsWrittenPixelForPixel) {
    for (const PngEncoding encoding : {PngEncoding::small, PngEncoding::fast})
        for (const int threads : {1, 3}) {
            const TempFolder dir;
            {
                PngWriteQueue queue(threads, 1, encoding);
                for (int n = 0; n < 12; ++n) queue.push(frame_name(dir, n), numbered_image(n));
                queue.finish();
            }
            int files = 0;
            for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
                EXPECT_EQ(e.path().filename().string().find(".lumigraph-tmp."), std::string::npos) << e.path();
                ++files;
            }
            EXPECT_EQ(files, 12);
            for (int n = 0; n < 12; ++n)
                EXPECT_TRUE(same_pixels(read_png(frame_name(dir, n)), numbered_image(n)))
                    << "frame " << n << ", " << threads << " writer(s)";
        }
}

TEST(PngWriteQueue, TheFastEncodingIsTheSamePictureInMoreBytes) {
    const TempFolder dir;
    Image smooth(256, 256);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) smooth.at(x, y) = {std::uint8_t(x), std::uint8_t(y), 128, 255};
    write_png(dir.file("small.png"), smooth, PngEncoding::small);
    write_png(dir.file("fast.png"), smooth, PngEncoding::fast);
    EXPECT_TRUE(same_pixels(read_png(dir.file("small.png")), read_png(dir.file("fast.png"))));
    EXPECT_GT(std::filesystem::file_size(dir / "fast.png"), std::filesystem::file_size(dir / "small.png"));
}

TEST(PngWriteQueue, AFailedWriteIsRethrownNamingTheFile) {
    const TempFolder dir;
    const std::string missing = dir.file("no/such/folder/frame.png");
    PngWriteQueue queue(1, 4, PngEncoding::fast);
    queue.push(frame_name(dir, 0), numbered_image(0));
    queue.push(missing, numbered_image(1));
    try {
        queue.finish();
        FAIL() << "finish() did not throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
    EXPECT_THROW(queue.push(frame_name(dir, 2), numbered_image(2)), Error);
    EXPECT_TRUE(same_pixels(read_png(frame_name(dir, 0)), numbered_image(0)));
    EXPECT_FALSE(std::filesystem::exists(frame_name(dir, 2)));
}

TEST(PngWriteQueue, TheDestructorWritesWhatWasPushed) {
    const TempFolder dir;
    {
        PngWriteQueue queue(2, 3, PngEncoding::fast);
        for (int n = 0; n < 5; ++n) queue.push(frame_name(dir, n), numbered_image(n));
    }
    for (int n = 0; n < 5; ++n) EXPECT_TRUE(same_pixels(read_png(frame_name(dir, n)), numbered_image(n))) << n;
}
