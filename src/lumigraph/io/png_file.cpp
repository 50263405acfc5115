// SPDX-License-Identifier: MIT
// PNG files through libpng's simplified png_image API, which reports errors without longjmp through our frames.
#include "lumigraph/io/png_file.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/png_fast_encoding.h"

#include <png.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sys/stat.h>
#include <vector>

namespace lumigraph {
namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// Frees libpng's state on every path, including after errors.
struct PngImage {
    png_image image{};
    PngImage() { image.version = PNG_IMAGE_VERSION; }
    ~PngImage() { png_image_free(&image); }
    PngImage(const PngImage&) = delete;
    PngImage& operator=(const PngImage&) = delete;
};

// A negative row stride tells libpng that the buffer holds the bottom row first: this is the one place rows flip.
png_int_32 bottom_up_stride(int width) {
    return -png_int_32(width) * 4;
}

} // namespace

bool has_png_signature(const unsigned char* bytes, std::size_t size) {
    return size >= 8 && png_sig_cmp(bytes, 0, 8) == 0;
}

void write_png(const std::string& path, const Image& image, PngEncoding encoding) {
    if (image.empty()) fail("{}: cannot write an empty image as PNG", path);
    if (encoding == PngEncoding::fast) {
        const std::vector<unsigned char> bytes = encode_png_fast(image);
        write_text_atomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
        return;
    }
    write_file_atomically(path, [&](const std::string& tmp_path) {
        PngImage png;
        png.image.width = png_uint_32(image.width());
        png.image.height = png_uint_32(image.height());
        png.image.format = PNG_FORMAT_RGBA;
        if (!png_image_write_to_file(&png.image, tmp_path.c_str(), 0, image.data(), bottom_up_stride(image.width()),
                                     nullptr))
            fail("{}: cannot write PNG: {}", path, png.image.message);
    });
}

Image read_png(const std::string& path) {
    check_input_file(path); // a FIFO would block fopen
    FilePtr file(std::fopen(path.c_str(), "rb"));
    if (!file) fail("{}: cannot open: {}", path, std::strerror(errno));
    unsigned char signature[8];
    const std::size_t got = std::fread(signature, 1, sizeof signature, file.get());
    if (!has_png_signature(signature, got)) fail("{}: not a PNG file (bad signature)", path);
    std::rewind(file.get());

    PngImage png;
    if (!png_image_begin_read_from_stdio(&png.image, file.get()))
        fail("{}: truncated or corrupt PNG header: {}", path, png.image.message);
    const png_uint_32 w = png.image.width, h = png.image.height;
    if (w < 1 || h < 1 || w > png_uint_32(max_image_side) || h > png_uint_32(max_image_side))
        fail("{}: PNG size {}x{} is outside 1..{} per side", path, w, h, max_image_side);
    // Deflate expands at most about 1032:1 and a PNG row needs at least 1 bit per pixel plus its filter byte: a file
    // too small to hold the rows it claims is corrupt. Checked before allocating w*h*4 bytes (a 545-byte file claiming
    // 30000x30000 pixels used to cost 3.5 GB and 20 s; found by fuzz/image_fuzzer).
    struct stat st {};
    if (::fstat(::fileno(file.get()), &st) == 0) { // not fseek: libpng goes on reading from where it is
        const auto file_bytes = std::uint64_t(st.st_size);
        const std::uint64_t min_raw_bytes = std::uint64_t(h) * (1 + (std::uint64_t(w) + 7) / 8);
        if (min_raw_bytes > file_bytes * 1100)
            fail("{}: truncated or corrupt PNG: {} bytes cannot hold {}x{} pixels", path, file_bytes, w, h);
    }
    check_decode_budget(path, "PNG", w, h);
    png.image.format = PNG_FORMAT_RGBA;
    Image image{static_cast<int>(w), static_cast<int>(h)};
    if (!png_image_finish_read(&png.image, nullptr, image.data(), bottom_up_stride(int(w)), nullptr))
        fail("{}: truncated or corrupt PNG: {}", path, png.image.message);
    return image;
}

} // namespace lumigraph
