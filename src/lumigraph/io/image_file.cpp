// SPDX-License-Identifier: MIT
// Image format dispatch on the file signature.
#include "lumigraph/io/image_file.h"

#include "lumigraph/core/error.h"
#include "lumigraph/io/jpeg_file.h"
#include "lumigraph/io/png_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace lumigraph {

Image read_image(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) fail("{}: cannot open: {}", path, std::strerror(errno));
    unsigned char signature[8] = {};
    const std::size_t got = std::fread(signature, 1, sizeof signature, file);
    std::fclose(file);
    if (has_png_signature(signature, got)) return read_png(path);
    if (has_jpeg_signature(signature, got)) return read_jpeg(path);
    fail("{}: not a PNG or JPEG file (unknown signature)", path);
}

} // namespace lumigraph
