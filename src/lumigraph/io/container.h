// SPDX-License-Identifier: MIT
// The light field container: one HDF5 file holding every slab's geometry and RGBA8 samples (schema: docs/container.md).
#pragma once

#include "lumigraph/compress/compressed_slab.h"
#include "lumigraph/lightfield/light_field.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lumigraph {

/// Raw samples only; a file with any compressed slab or any depth map says 2 (older readers then refuse it by its
/// version).
inline constexpr int container_schema_version = 1;
inline constexpr int container_compressed_schema_version = 2;

/// Writes `light_field` to `path` atomically (temporary file in the same folder, then rename).
void write_light_field(const std::string& path, const LightField& light_field);
/// Writes compressed slabs (schema version 2) to `path` atomically.
void write_compressed_light_field(const std::string& path, const std::vector<CompressedSlab>& slabs);

/// Opens a container: memory-maps each slab's contiguous samples (or reads them in one bulk read where they cannot be
/// mapped). Validates everything first; throws lumigraph::Error naming the file and the field on any problem.
/// Compressed slabs are decoded into raw samples in memory on `threads` workers (0: every hardware thread).
LightField read_light_field(const std::string& path, int threads = 0);

/// A container as stored: raw slabs (mapped or read) and, for each compressed slab, an empty Slab in `raw` and its
/// payload in `compressed` (zstd indices already decoded), not decoded: for a renderer that decodes tiles on demand
/// (render/decoded/decoded_tile_cache.h).
struct StoredLightField {
    std::vector<Slab> raw;
    std::vector<std::optional<CompressedSlab>> compressed;
    bool any_compressed() const;
};
/// Opens a container as read_light_field does (every check first) without decoding its compressed slabs.
StoredLightField read_stored_light_field(const std::string& path);
/// Decodes the compressed slabs of `stored` whole, in parallel on `threads` workers (0: every hardware thread);
/// `path` names the file in errors.
LightField decode_stored_light_field(StoredLightField stored, const std::string& path, int threads = 0);
/// Opens a container as read_light_field does, but holds only the ST nodes where owned[slab][k * ns + i] is non-zero
/// (distributed rendering): every slab is a share slab, one zero image standing for the other nodes. Contiguous raw
/// slabs map only the owned node images (Slab::share_view over a SparseFileMapping: as with read_light_field, only
/// the pages a view reads become resident, here of the owned nodes alone); compressed and chunked slabs are decoded
/// whole first, then cut into a compact store (Slab::share; their peak memory is the whole slab's). A non-zero
/// `memory_limit` refuses, naming the file, a share whose node images (plus any slab decoded whole) exceed it.
LightField read_light_field_share(const std::string& path, const std::vector<std::vector<std::uint8_t>>& owned,
                                  int threads = 0, std::uint64_t memory_limit = 0);

/// What `lumigraph info` reports, read without touching the samples.
struct ContainerInfo {
    int schema_version = 0;
    std::vector<SlabGeometry> slabs;
    /// Bytes each slab's samples occupy in the file (less than in memory where compressed).
    std::vector<std::uint64_t> slab_stored_bytes;
    /// "raw", "bc1", "vq" or "vq+zstd" per slab.
    std::vector<std::string> slab_codecs;
    /// Whether each slab stores a depth map (Slab::depth).
    std::vector<bool> slab_has_depth;
    /// And where it came from (its "origin" attribute; unknown without one).
    std::vector<DepthOrigin> slab_depth_origins;
    std::uint64_t file_bytes = 0;   ///< size of the file
    std::uint64_t sample_bytes = 0; ///< all slabs' samples in memory (RGBA8)
};
ContainerInfo read_container_info(const std::string& path);

} // namespace lumigraph
