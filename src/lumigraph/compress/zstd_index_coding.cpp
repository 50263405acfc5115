// SPDX-License-Identifier: MIT
#include "lumigraph/compress/zstd_index_coding.h"

#include "lumigraph/core/error.h"

#include <zstd.h>

namespace lumigraph {

std::vector<std::uint8_t> zstd_code_indices(const std::vector<std::uint16_t>& indices, int level) {
    const std::size_t n = indices.size();
    std::vector<std::uint8_t> planes(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        planes[i] = std::uint8_t(indices[i] & 0xff);
        planes[n + i] = std::uint8_t(indices[i] >> 8);
    }
    std::vector<std::uint8_t> out(ZSTD_compressBound(planes.size()));
    const std::size_t size = ZSTD_compress(out.data(), out.size(), planes.data(), planes.size(), level);
    if (ZSTD_isError(size)) fail("zstd: cannot code the VQ indices: {}", ZSTD_getErrorName(size));
    out.resize(size);
    return out;
}

std::vector<std::uint16_t> zstd_decode_indices(const std::uint8_t* bytes, std::size_t size, std::size_t count,
                                               const std::string& source) {
    const unsigned long long content = ZSTD_getFrameContentSize(bytes, size);
    if (content == ZSTD_CONTENTSIZE_ERROR) fail("{}: not a zstd frame ({} bytes)", source, size);
    if (content != 2ull * count)
        fail("{}: zstd frame holds {} bytes, expected {} ({} uint16 indices)", source,
             content == ZSTD_CONTENTSIZE_UNKNOWN ? std::string("an unknown number of") : std::to_string(content),
             2 * count, count);
    std::vector<std::uint8_t> planes(2 * count);
    const std::size_t got = ZSTD_decompress(planes.data(), planes.size(), bytes, size);
    if (ZSTD_isError(got)) fail("{}: corrupt zstd frame: {}", source, ZSTD_getErrorName(got));
    if (got != planes.size()) fail("{}: zstd frame decoded to {} bytes, expected {}", source, got, planes.size());
    std::vector<std::uint16_t> indices(count);
    for (std::size_t i = 0; i < count; ++i) indices[i] = std::uint16_t(planes[i] | (planes[count + i] << 8));
    return indices;
}

} // namespace lumigraph
