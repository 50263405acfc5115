// SPDX-License-Identifier: MIT
// A window of a file mapped read-only only where asked; zeros everywhere else in it, and a zero tail after it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lumigraph::detail {

/// Byte ranges [begin, end), relative to the window's start, ascending and not overlapping.
using ByteRanges = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

class SparseFileMapping {
  public:
    /// Maps bytes [offset, offset + bytes) of `path`: the pages that hold `ranges` privately from the file, the other
    /// pages of the window and `tail_bytes` after it (from tail_offset()) as zeros from anonymous memory, which costs
    /// only the pages that are read. Each range is its own mapping, so a fault in one never maps file pages outside it
    /// (the kernel's fault-around stops at a mapping's end). Throws lumigraph::Error naming the file on failure, or if
    /// the window runs past the file's end.
    static std::shared_ptr<const SparseFileMapping> open(const std::string& path, std::uint64_t offset,
                                                         std::uint64_t bytes, const ByteRanges& ranges,
                                                         std::size_t tail_bytes);

    SparseFileMapping(const SparseFileMapping&) = delete;
    SparseFileMapping& operator=(const SparseFileMapping&) = delete;
    ~SparseFileMapping();

    /// File byte `offset`.
    const std::byte* data() const { return m_data; }
    /// Where the zero tail starts, relative to data(): at least `bytes`, a multiple of 4 (one RGBA8 texel).
    std::size_t tail_offset() const { return m_tail_offset; }

  private:
    SparseFileMapping() = default;

    void* m_base = nullptr;
    std::size_t m_span = 0;
    const std::byte* m_data = nullptr;
    std::size_t m_tail_offset = 0;
};

} // namespace lumigraph::detail
