// SPDX-License-Identifier: MIT
// Image format dispatch on the file signature.
#include "lumigraph/io/image_file.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/jpeg_file.h"
#include "lumigraph/io/png_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace lumigraph {

std::uint64_t decode_budget_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    const std::uint64_t half_memory = pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) / 2 : ~0ull;
    return std::min(max_decoded_image_bytes, half_memory);
}

void check_decode_budget(const std::string& path, const char* format, std::uint64_t width, std::uint64_t height) {
    const std::uint64_t budget = decode_budget_bytes();
    const std::uint64_t bytes = width * height * 4; // each side is below 2^32: no overflow
    if (bytes > budget)
        fail("{}: {} of {}x{} pixels would take {} MiB decoded, more than the {} MiB one image may take", path, format,
             width, height, bytes >> 20, budget >> 20);
}

Image read_image(const std::string& path) {
    check_input_file(path); // a FIFO would block fopen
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
