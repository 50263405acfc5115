// SPDX-License-Identifier: MIT
// VQ indices as one zstd frame: the uint16 indices split into two byte planes (all low bytes, then all high
// bytes), which zstd codes better than interleaved words.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lumigraph {

std::vector<std::uint8_t> zstd_code_indices(const std::vector<std::uint16_t>& indices, int level);
/// Inverse of zstd_code_indices; throws lumigraph::Error naming `source` unless `bytes` is one sound zstd frame of
/// exactly `count` indices.
std::vector<std::uint16_t> zstd_decode_indices(const std::uint8_t* bytes, std::size_t size, std::size_t count,
                                               const std::string& source);

} // namespace lumigraph
