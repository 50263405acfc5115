// SPDX-License-Identifier: MIT
// How much memory this process could still commit without the kernel reclaiming or killing: for choosing to commit
// a large range up front (the decoded-tile cache) only where it surely fits.
#pragma once

#include <cstdint>

namespace lumigraph {

/// The smaller of the kernel's MemAvailable (/proc/meminfo) and, where this process's memory cgroup has a limit
/// (v2: memory.max, v1: memory.limit_in_bytes), that limit less the cgroup's usage. 0 where neither can be read.
std::uint64_t available_memory_bytes();

} // namespace lumigraph
