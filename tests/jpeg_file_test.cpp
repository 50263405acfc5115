// SPDX-License-Identifier: MIT
// JPEG files: decoding with row 0 at the bottom, greyscale, and errors naming the file for damaged files.
#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/jpeg_file.h"
#include "support/errors.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <jpeglib.h>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

// Encodes a picture whose top half (in the file) is white and bottom half black, or a colour gradient.
std::string encode_jpeg(int w, int h, int components, bool top_white) {
    jpeg_compress_struct cinfo;
    jpeg_error_mgr errors;
    cinfo.err = jpeg_std_error(&errors);
    jpeg_create_compress(&cinfo);
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&cinfo, &buffer, &size);
    cinfo.image_width = JDIMENSION(w);
    cinfo.image_height = JDIMENSION(h);
    cinfo.input_components = components;
    cinfo.in_color_space = components == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 95, TRUE);
    jpeg_start_compress(&cinfo, TRUE);
    std::vector<unsigned char> row(std::size_t(w) * components);
    while (cinfo.next_scanline < cinfo.image_height) {
        const bool top = int(cinfo.next_scanline) < h / 2;
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < components; ++c)
                row[std::size_t(x) * components + c] =
                    top_white ? (top ? 255 : 0) : static_cast<unsigned char>((x * 4 + c * 60) & 0xff);
        JSAMPROW p = row.data();
        jpeg_write_scanlines(&cinfo, &p, 1);
    }
    jpeg_finish_compress(&cinfo);
    std::string bytes(reinterpret_cast<char*>(buffer), size);
    jpeg_destroy_compress(&cinfo);
    std::free(buffer);
    return bytes;
}

} // namespace

TEST(JpegFile, TopOfTheFileIsTheLastRow) {
    const TempFolder f;
    for (int components : {1, 3}) {
        const std::string path = f.file("orientation.jpg");
        write_bytes(path, encode_jpeg(32, 32, components, true));
        for (const Image& image : {read_jpeg(path), read_image(path)}) {
            ASSERT_EQ(image.width(), 32);
            ASSERT_EQ(image.height(), 32);
            EXPECT_GT(image.at(10, 28).r, 240);
            EXPECT_GT(image.at(10, 28).b, 240);
            EXPECT_LT(image.at(10, 3).g, 15);
            EXPECT_EQ(image.at(10, 3).a, 255);
        }
    }
}

TEST(JpegFile, ColourIsDecodedNearTheOriginal) {
    const TempFolder f;
    const std::string path = f.file("colour.jpg");
    write_bytes(path, encode_jpeg(48, 16, 3, false));
    const Image image = read_jpeg(path);
    // Smooth horizontal ramps survive quality-95 compression to within a few levels.
    EXPECT_NEAR(image.at(20, 8).r, 80, 6);
    EXPECT_NEAR(image.at(20, 8).g, 140, 6);
    EXPECT_NEAR(image.at(20, 8).b, 200, 6);
}

TEST(JpegFile, MissingAndForeignFilesNameTheFile) {
    const TempFolder f;
    const std::string missing = f.file("missing.jpg");
    expect_error_naming(missing, [&] { read_jpeg(missing); });
    const std::string text = f.file("text.jpg");
    write_bytes(text, "not a jpeg at all");
    expect_error_naming(text, [&] { read_jpeg(text); });
    expect_error_naming(text, [&] { read_image(text); });
}

TEST(JpegFile, TruncatedAndCorruptFilesGiveErrors) {
    const TempFolder f;
    const std::string bytes = encode_jpeg(64, 64, 3, false);
    const std::string bad = f.file("bad.jpg");
    for (std::size_t keep : {std::size_t(3), std::size_t(30), std::size_t(200), bytes.size() / 2, bytes.size() - 2}) {
        write_bytes(bad, bytes.substr(0, keep));
        expect_error_naming(bad, [&] { read_jpeg(bad); });
        expect_error_naming(bad, [&] { read_image(bad); });
    }
    // A marker-like byte pair in the middle of the entropy-coded data.
    std::string corrupt = bytes;
    corrupt[bytes.size() / 2] = char(0xFF);
    corrupt[bytes.size() / 2 + 1] = char(0xD9);
    write_bytes(bad, corrupt);
    expect_error_naming(bad, [&] { read_jpeg(bad); });
}
