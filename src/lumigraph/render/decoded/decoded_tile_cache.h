// SPDX-License-Identifier: MIT
// The decoded-tile cache of the CPU methods: a compressed slab's samples are decoded band by band (whole rows of one
// node image: render/tiled/tile_layout.h, TileLayout::row_bands) into the place they would have in the raw slab, only
// the bands a frame needs and that are not resident, in parallel, under a memory budget.
#pragma once

#include "lumigraph/io/container.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/slab_contrast.h"
#include "lumigraph/render/tiled/tile_layout.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lumigraph {

/// Default --decode-budget: the decoded bands a cache keeps resident (MiB).
inline constexpr double default_decode_budget_mib = 256;

/// The band height a cache uses for slab `g` unless told otherwise: a multiple of 4 rows (BC1 blocks) of about
/// 16 KiB, or the whole image. decode_rate's analysis counts bands by the same rule.
int default_rows_per_band(const SlabGeometry& g);

/// What make_resident did for one frame.
struct FrameDecode {
    std::int64_t needed = 0;        ///< bands of compressed slabs the frame reads
    std::int64_t decoded = 0;       ///< of those, decoded now (not resident before)
    std::int64_t evicted = 0;       ///< bands dropped to stay within the budget
    double decode_ms = 0;           ///< wall time of decoding (and evicting)
    std::size_t resident_bytes = 0; ///< decoded bytes resident after the frame (of bands: with huge pages the
                                    ///< process holds whole 2 MiB pages around them, at most the raw size)
    bool over_budget = false;       ///< the frame alone needs more than the budget (all its bands kept anyway)
};

/// Each compressed slab's samples live in an address range of their raw size, reserved but not committed: a band's
/// pages are committed by decoding into them and given back (madvise) when the band is evicted; the rest reads as
/// zeros. (Where the budget holds every band and the memory available does twice, every page is committed up front
/// instead, as reading a raw slab would: docs/compression.md.) So light_field() is the raw light field's layout, and
/// the rt and sw kernels read it unchanged, but only the resident bands hold the decoded samples. Raw slabs of the
/// container are used as they are (always resident). Not thread-safe: one renderer at a time.
class DecodedTileCache {
  public:
    /// `budget_bytes` bounds the resident decoded bands between frames. `rows_per_band` (0: about 16 KiB per band,
    /// a multiple of 4 rows) sets the band height. Throws lumigraph::Error naming `source` if a payload is
    /// inconsistent (compress/compressed_rows.h: validate_compressed_payload) or the address space cannot be reserved.
    DecodedTileCache(StoredLightField stored, std::size_t budget_bytes, const std::string& source,
                     int rows_per_band = 0);
    ~DecodedTileCache();
    DecodedTileCache(const DecodedTileCache&) = delete;
    DecodedTileCache& operator=(const DecodedTileCache&) = delete;

    /// The light field the renderers read: raw slabs and views of the reserved ranges.
    const LightField& light_field() const { return m_light_field; }
    const TileLayout& layout() const { return m_layout; }
    std::size_t budget_bytes() const { return m_budget_bytes; }
    /// Decoded bytes resident now.
    std::size_t resident_bytes() const { return m_resident_bytes; }

    /// Makes every band of `bands` (TileLayout ids, any order, repeats allowed; bands of raw slabs are ignored)
    /// resident, decoding the missing ones on `pool` in parallel, then evicts the least recently needed bands not
    /// in `bands` until the budget holds.
    FrameDecode make_resident(const std::vector<std::size_t>& bands, WorkerPool& pool);

    /// detail::slab_contrast of slab `slab` as if decoded whole, from single decoded samples (sw's resolution rule).
    SlabContrast contrast(int slab) const;

  private:
    struct Reservation;
    std::size_t band_bytes(std::size_t band) const;
    void evict(std::size_t band);

    StoredLightField m_stored;
    std::vector<std::shared_ptr<Reservation>> m_reservations; ///< per slab; null for raw slabs
    LightField m_light_field;
    TileLayout m_layout;
    std::size_t m_budget_bytes = 0, m_resident_bytes = 0;
    std::vector<std::int64_t> m_last_needed; ///< per band: frame that last needed it; -1: not resident
    std::vector<std::size_t> m_resident;     ///< resident band ids (unordered)
    std::vector<std::uint8_t> m_mark;        ///< per band: needed this frame (scratch)
    std::int64_t m_frame = 0;
};

} // namespace lumigraph
