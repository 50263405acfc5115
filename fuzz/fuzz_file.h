// SPDX-License-Identifier: MIT
// A scratch file that holds the fuzzer's current input, for readers that take a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace lumigraph::fuzz {

/// Replaces the contents of this process's scratch file (in $TMPDIR or /tmp, named with `suffix`) with `data`
/// and returns its path. The file is removed when the process exits normally.
const std::string& write_scratch_file(const std::uint8_t* data, std::size_t size, const char* suffix);

} // namespace lumigraph::fuzz
