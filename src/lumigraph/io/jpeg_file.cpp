// SPDX-License-Identifier: MIT
// JPEG decoding with libjpeg(-turbo); library errors longjmp back to one C-only frame, never through C++ objects.
#include "lumigraph/io/jpeg_file.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

namespace lumigraph {
namespace {

/// A JPEG of the largest image accepted (16384^2) at top quality stays well below this.
constexpr std::size_t max_jpeg_file_bytes = std::size_t(1) << 30;

// libjpeg's error manager extended with a jump target and room for the first message.
struct ErrorManager {
    jpeg_error_mgr base;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

extern "C" void on_error_exit(j_common_ptr cinfo) {
    auto* errors = reinterpret_cast<ErrorManager*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

// Warnings (level -1) mean corrupt or truncated data: treat them as errors. Trace messages (level >= 0) are ignored.
extern "C" void on_emit_message(j_common_ptr cinfo, int level) {
    if (level < 0) on_error_exit(cinfo);
}

enum class DecodeStatus { ok, error, too_large, over_budget };

// Everything between setjmp and a possible longjmp lives in this function and in libjpeg: only trivially destructible
// locals here. Output is 4 bytes per pixel: RGBA, or CMYK for CMYK/YCCK files.
struct DecodeTarget {
    std::vector<unsigned char>* pixels;
    int width = 0, height = 0;
    std::uint64_t budget_bytes = 0; ///< decoded bytes allowed (check_decode_budget says why it is exceeded)
    bool cmyk = false, adobe_cmyk = false;
};

DecodeStatus decode(const unsigned char* bytes, std::size_t size, DecodeTarget& target, char* message) {
    jpeg_decompress_struct cinfo;
    ErrorManager errors;
    cinfo.err = jpeg_std_error(&errors.base);
    errors.base.error_exit = on_error_exit;
    errors.base.emit_message = on_emit_message;
    errors.message[0] = '\0';
    if (setjmp(errors.jump)) {
        std::memcpy(message, errors.message, JMSG_LENGTH_MAX);
        jpeg_destroy_decompress(&cinfo);
        return DecodeStatus::error;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, bytes, static_cast<unsigned long>(size));
    jpeg_read_header(&cinfo, TRUE);
    const bool cmyk = cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
    cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    jpeg_calc_output_dimensions(&cinfo);
    if (cinfo.output_width < 1 || cinfo.output_height < 1 || cinfo.output_width > JDIMENSION(max_image_side) ||
        cinfo.output_height > JDIMENSION(max_image_side)) {
        target.width = int(cinfo.output_width);
        target.height = int(cinfo.output_height);
        jpeg_destroy_decompress(&cinfo);
        return DecodeStatus::too_large;
    }
    target.width = int(cinfo.output_width);
    target.height = int(cinfo.output_height);
    if (std::uint64_t(target.width) * std::uint64_t(target.height) * 4 > target.budget_bytes) {
        jpeg_destroy_decompress(&cinfo);
        return DecodeStatus::over_budget;
    }
    target.cmyk = cmyk;
    target.adobe_cmyk = cmyk && cinfo.saw_Adobe_marker;
    jpeg_start_decompress(&cinfo);
    // Rows in file order (top first). The buffer grows with the rows decoded, so a tiny file that claims a huge size
    // and ends early costs what it decoded, not gigabytes (found by fuzz/image_fuzzer).
    const std::size_t row_bytes = std::size_t(target.width) * 4, total_bytes = row_bytes * std::size_t(target.height);
    while (cinfo.output_scanline < cinfo.output_height) {
        try {
            const std::size_t needed = (std::size_t(cinfo.output_scanline) + 1) * row_bytes;
            if (needed > target.pixels->capacity()) // doubling, but never past the whole image
                target.pixels->reserve(std::min(total_bytes, std::max(needed, 2 * target.pixels->capacity())));
            target.pixels->resize(needed);
        } catch (...) {
            jpeg_destroy_decompress(&cinfo);
            throw;
        }
        JSAMPROW row = target.pixels->data() + std::size_t(cinfo.output_scanline) * row_bytes;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    jpeg_destroy_decompress(&cinfo);
    return DecodeStatus::ok;
}

} // namespace

bool has_jpeg_signature(const unsigned char* bytes, std::size_t size) {
    return size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

Image read_jpeg(const std::string& path) {
    const std::string bytes = read_file_bytes(path, max_jpeg_file_bytes);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    if (!has_jpeg_signature(data, bytes.size())) fail("{}: not a JPEG file (bad signature)", path);

    std::vector<unsigned char> pixels;
    DecodeTarget target{&pixels};
    target.budget_bytes = decode_budget_bytes();
    char message[JMSG_LENGTH_MAX] = {};
    switch (decode(data, bytes.size(), target, message)) {
    case DecodeStatus::error:
        fail("{}: truncated or corrupt JPEG: {}", path, message);
    case DecodeStatus::too_large:
        fail("{}: JPEG size {}x{} is outside 1..{} per side", path, target.width, target.height, max_image_side);
    case DecodeStatus::over_budget:
        check_decode_budget(path, "JPEG", std::uint64_t(target.width), std::uint64_t(target.height));
        fail("{}: JPEG of {}x{} pixels is too large to decode", path, target.width, target.height);
    case DecodeStatus::ok:
        break;
    }

    Image image(target.width, target.height);
    const std::size_t n = std::size_t(target.width) * target.height;
    const auto w = std::size_t(target.width), h = std::size_t(target.height);
    for (std::size_t p = 0; p < n; ++p) {
        const unsigned char* s = pixels.data() + 4 * p;
        Rgba8& d = image.data()[(h - 1 - p / w) * w + p % w]; // the top row last: row 0 is the bottom
        if (!target.cmyk) {
            d = {s[0], s[1], s[2], 255};
            continue;
        }
        // Adobe writers store CMYK inverted (0 = full ink); others store it plainly.
        const auto ink_free = [&](unsigned char v) { return target.adobe_cmyk ? unsigned(v) : 255u - v; };
        const unsigned k = ink_free(s[3]);
        const auto channel = [&](unsigned char v) { return std::uint8_t((ink_free(v) * k + 127) / 255); };
        d = {channel(s[0]), channel(s[1]), channel(s[2]), 255};
    }
    return image;
}

} // namespace lumigraph
