// SPDX-License-Identifier: MIT
// Internal entry points of the container reader: the metadata check in a child process, and the readers
// without it.
#pragma once

#include "lumigraph/io/container.h"
#include "lumigraph/io/crash_isolation.h"

#include <string>

namespace lumigraph::detail {

/// Seconds the child may take to validate a container's metadata (a few ms normally) before it counts as
/// hung.
inline constexpr unsigned container_check_time_limit_s = 30;

/// Opens `path` with HDF5 and runs every metadata check of read_container_info in a forked child; the samples
/// are not read. Call with the HDF5 lock held (detail::Hdf5Lock): then no other thread is inside HDF5 when
/// the child is made, and HDF5's global state is consistent in the child. `library_crashed` means HDF5 itself
/// crashed.
IsolatedResult check_container_in_child(const std::string& path);

/// read_light_field and read_container_info without the child: HDF5 runs in this process only. For the fuzzer
/// and for callers that have checked the file already; a corrupt file may crash HDF5 (docs/container.md).
LightField read_light_field_in_process(const std::string& path);
ContainerInfo read_container_info_in_process(const std::string& path);

} // namespace lumigraph::detail
