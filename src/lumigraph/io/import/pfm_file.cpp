// SPDX-License-Identifier: MIT
// PFM reader.
#include "lumigraph/io/import/pfm_file.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace lumigraph {

FloatImage read_pfm(const std::string& path) {
    const std::string bytes = read_text_file(path);
    std::istringstream header(bytes);
    std::string magic;
    FloatImage img;
    double scale = 0;
    header >> magic >> img.width >> img.height >> scale;
    if (!header || (magic != "Pf" && magic != "PF")) fail("{}: not a PFM file (bad header)", path);
    if (img.width <= 0 || img.height <= 0 || img.width > 65536 || img.height > 65536 || scale == 0)
        fail("{}: bad PFM size {}x{} or scale {}", path, img.width, img.height, scale);
    const std::size_t start = std::size_t(header.tellg()) + 1; // one whitespace byte ends the header
    const int channels = magic == "PF" ? 3 : 1;
    const std::size_t n = std::size_t(img.width) * img.height;
    if (bytes.size() < start + n * channels * 4)
        fail("{}: truncated: {} bytes of samples, expected {}", path, bytes.size() - start, n * channels * 4);
    const bool little = scale < 0;
    img.values.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        std::uint32_t u;
        std::memcpy(&u, bytes.data() + start + p * channels * 4, 4);
        if (little != (std::endian::native == std::endian::little)) u = __builtin_bswap32(u);
        img.values[p] = std::bit_cast<float>(u);
    }
    return img;
}

} // namespace lumigraph
