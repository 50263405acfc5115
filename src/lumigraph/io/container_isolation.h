// SPDX-License-Identifier: MIT
// Internal entry points of the container reader: the metadata check in a child process, and the readers
// without it.
#pragma once

#include "lumigraph/io/container.h"
#include "lumigraph/io/crash_isolation.h"

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace lumigraph::detail {

/// How much CPU time the child may use to validate the metadata of a file of `file_bytes` bytes before it counts
/// as hung (run_isolated): a base for the fork and HDF5's set-up, plus an allowance per MiB for metadata that grows
/// with the file (a chunked dataset's index). Sound containers take milliseconds; the margin covers ASan
/// (docs/container.md has the measurements), and being CPU time it does not shrink on a loaded machine.
constexpr std::chrono::milliseconds container_check_time_limit(std::uint64_t file_bytes) {
    constexpr std::uint64_t base_ms = 2000, ms_per_mib = 100;
    return std::chrono::milliseconds(base_ms + file_bytes * ms_per_mib / (1u << 20));
}

/// Opens `path` with HDF5 and runs every metadata check of read_container_info in a forked child; the samples
/// are not read; at most container_check_time_limit(its size). Call with the HDF5 lock held
/// (detail::Hdf5Lock): then no other thread is inside HDF5 when the child is made, and HDF5's global state is
/// consistent in the child. `library_crashed` means HDF5 itself crashed.
IsolatedResult check_container_in_child(const std::string& path);
/// The same under another limit (to measure the margin the size-based one leaves: fuzz/check_time.cpp).
IsolatedResult check_container_in_child(const std::string& path, std::chrono::milliseconds time_limit);

/// read_light_field and read_container_info without the child: HDF5 runs in this process only. For the fuzzer
/// and for callers that have checked the file already; a corrupt file may crash HDF5 (docs/container.md).
LightField read_light_field_in_process(const std::string& path);

/// What read_light_field reads under the HDF5 lock; compressed slabs are decoded afterwards, outside the lock.
StoredLightField read_container_slabs_in_process(const std::string& path);
ContainerInfo read_container_info_in_process(const std::string& path);

} // namespace lumigraph::detail
