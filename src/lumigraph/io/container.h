// SPDX-License-Identifier: MIT
// The light field container: one HDF5 file holding every slab's geometry and RGBA8 samples (schema: docs/container.md).
#pragma once

#include "lumigraph/lightfield/light_field.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lumigraph {

inline constexpr int container_schema_version = 1;

/// Writes `light_field` to `path` atomically (temporary file in the same folder, then rename).
void write_light_field(const std::string& path, const LightField& light_field);

/// Opens a container: memory-maps each slab's contiguous samples (or reads them in one bulk read where they cannot be
/// mapped). Validates everything first; throws lumigraph::Error naming the file and the field on any problem.
LightField read_light_field(const std::string& path);

/// What `lumigraph info` reports, read without touching the samples.
struct ContainerInfo {
    int schema_version = 0;
    std::vector<SlabGeometry> slabs;
    /// Bytes each slab's samples occupy in the file (less than in memory where compressed).
    std::vector<std::uint64_t> slab_stored_bytes;
    std::uint64_t file_bytes = 0;   ///< size of the file
    std::uint64_t sample_bytes = 0; ///< all slabs' samples in memory (RGBA8)
};
ContainerInfo read_container_info(const std::string& path);

} // namespace lumigraph
