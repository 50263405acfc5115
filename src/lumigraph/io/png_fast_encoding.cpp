// SPDX-License-Identifier: MIT
// PNG's container is a signature and length-typed chunks, each with a CRC-32 (PNG specification, sections 5.2-5.3):
// here IHDR, the zlib stream in IDATs (one below 1 GiB), IEND. Compression and CRC are libdeflate's.
#include "lumigraph/io/png_fast_encoding.h"

#include "lumigraph/core/error.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>

namespace lumigraph {
namespace {

struct CompressorFree {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
    const unsigned char bytes[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                                    static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
    out.insert(out.end(), bytes, bytes + 4);
}

// Length, type, data, and the CRC-32 of type and data.
void add_chunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data, std::size_t size) {
    put_u32(out, static_cast<std::uint32_t>(size));
    const std::size_t type_at = out.size();
    out.insert(out.end(), type, type + 4);
    if (size > 0) out.insert(out.end(), data, data + size);
    put_u32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, &out[type_at], 4 + size)));
}

} // namespace

std::vector<unsigned char> encode_png_fast(const Image& image) {
    LUMIGRAPH_CHECK(!image.empty());
    const std::size_t row_bytes = std::size_t(image.width()) * 4;
    const int height = image.height();

    // Filter type 2 (Up) on every row: the difference to the row above (zero above the first), top row first.
    // Scratch kept per thread: a frame's megabytes, freshly allocated, cost more in page faults than in compression.
    thread_local std::vector<unsigned char> filtered, stream;
    filtered.resize((row_bytes + 1) * std::size_t(height));
    for (int r = 0; r < height; ++r) {
        const auto* row = reinterpret_cast<const unsigned char*>(image.row(height - 1 - r));
        const auto* above = r == 0 ? nullptr : reinterpret_cast<const unsigned char*>(image.row(height - r));
        unsigned char* out = &filtered[(row_bytes + 1) * std::size_t(r)];
        out[0] = 2;
        if (above == nullptr)
            std::memcpy(out + 1, row, row_bytes);
        else
            for (std::size_t i = 0; i < row_bytes; ++i) out[1 + i] = static_cast<unsigned char>(row[i] - above[i]);
    }

    const std::unique_ptr<libdeflate_compressor, CompressorFree> compressor(libdeflate_alloc_compressor(1));
    if (!compressor) fail("cannot allocate a PNG compressor (out of memory)");
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), filtered.size());

    // A chunk holds less than 2^31 bytes; the largest images need several IDATs, which readers concatenate.
    constexpr std::size_t max_chunk = std::size_t(1) << 30;
    stream.resize(bound);
    const std::size_t size =
        libdeflate_zlib_compress(compressor.get(), filtered.data(), filtered.size(), stream.data(), bound);
    LUMIGRAPH_CHECK(size > 0 && size <= bound);

    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.reserve(size + 12 * (size / max_chunk + 1) + 64); // the stream's size, known now: no page beyond it
    std::vector<unsigned char> header;
    put_u32(header, static_cast<std::uint32_t>(image.width()));
    put_u32(header, static_cast<std::uint32_t>(height));
    header.insert(header.end(), {8, 6, 0, 0, 0}); // 8 bits per channel, RGBA, deflate, adaptive filters, no interlace
    add_chunk(png, "IHDR", header.data(), header.size());
    for (std::size_t at = 0; at < size; at += max_chunk)
        add_chunk(png, "IDAT", stream.data() + at, std::min(max_chunk, size - at));

    add_chunk(png, "IEND", nullptr, 0);
    constexpr std::size_t keep_bytes = (std::size_t(4096) * 4 + 1) * 4096 * 2; // up to a 4096^2 frame's, kept
    if (filtered.capacity() > keep_bytes) std::vector<unsigned char>().swap(filtered);
    if (stream.capacity() > keep_bytes) std::vector<unsigned char>().swap(stream);
    return png;
}

} // namespace lumigraph
