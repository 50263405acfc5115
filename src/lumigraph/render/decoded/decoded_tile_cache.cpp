// SPDX-License-Identifier: MIT
#include "lumigraph/render/decoded/decoded_tile_cache.h"

#include "lumigraph/compress/compressed_rows.h"
#include "lumigraph/core/available_memory.h"
#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/render/cpu/sw_frame.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace lumigraph {

namespace {
#ifdef MADV_POPULATE_WRITE
constexpr int populate_write = MADV_POPULATE_WRITE;
#else
constexpr int populate_write = 23; // Linux's value; older headers lack it
#endif
} // namespace

/// An address range of a slab's raw size: anonymous, not backed until written (untouched pages read as zeros).
struct DecodedTileCache::Reservation {
    void* base = nullptr;
    std::size_t bytes = 0;
    bool whole = false; ///< every page committed when the reservation was made
    /// `all_bands`: the budget holds every band, so 2 MiB pages cannot make the resident set exceed it; `up_front`:
    /// and the memory available holds every compressed slab decoded twice, so the whole range is committed now.
    Reservation(std::size_t n, const std::string& source, bool all_bands, bool up_front)
        : bytes(std::max<std::size_t>(n, 1)) {
        base = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (base == MAP_FAILED)
            fail("{}: cannot reserve {} MiB of address space for decoded samples: {}", source, bytes >> 20,
                 std::strerror(errno));
        // Where the budget holds every band, the whole range is committed now, in 2 MiB pages, as reading a raw
        // slab would (fruit's 256 MiB: 12-14 ms on this project's VMs): committed as bands first decode, the same
        // pages cost fruit's first frame about 200 ms and later frames of a moving path 12-25 ms wherever they
        // reached new ones (docs/compression.md). Otherwise a 16 KiB band must not commit a 2 MiB huge page.
        // (Not where that would take more than half the memory available: a budget set high to mean "no limit" must
        // not commit slabs that do not fit; there the bands commit as they decode.)
        madvise(base, bytes, all_bands ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
        if (all_bands && up_front) whole = madvise(base, bytes, populate_write) == 0; // (MADV_POPULATE_WRITE: 5.14)
    }
    ~Reservation() { munmap(base, bytes); }
    /// Commits the pages of [p, p + n) in one call: on this project's VMs a page fault costs about 100 us, a page
    /// committed by MADV_POPULATE_WRITE in a long run about 2.4 us (docs/compression.md). Where the kernel lacks it
    /// (before 5.14), the decode's own writes fault the pages in.
    void commit(const void* p, std::size_t n) const {
        if (whole) return;
        const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
        const std::uintptr_t lo = std::uintptr_t(p) / page * page;
        const std::uintptr_t hi = (std::uintptr_t(p) + n + page - 1) / page * page;
        madvise(reinterpret_cast<void*>(lo), hi - lo, populate_write);
    }
    /// Gives back the pages that lie wholly inside [p, p + n): their contents were one band's alone.
    void release(const void* p, std::size_t n) const {
        const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
        const std::uintptr_t lo = (std::uintptr_t(p) + page - 1) / page * page;
        const std::uintptr_t hi = (std::uintptr_t(p) + n) / page * page;
        if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
    }
};

int default_rows_per_band(const SlabGeometry& g) {
    const std::size_t row_bytes = std::size_t(g.nu) * sizeof(Rgba8);
    int rows = 4;
    while (std::size_t(rows) * row_bytes < 16 * 1024 && rows < g.nv) rows *= 2;
    return rows;
}

DecodedTileCache::DecodedTileCache(StoredLightField stored, std::size_t budget_bytes, const std::string& source,
                                   int rows_per_band)
    : m_stored(std::move(stored)), m_layout(TileLayout::row_bands({}, {})), m_budget_bytes(budget_bytes) {
    std::vector<Slab> slabs;
    std::vector<SlabGeometry> geometries;
    std::vector<int> rows;
    std::size_t decoded_bytes = 0; // of every compressed slab, decoded
    for (const auto& c : m_stored.compressed)
        if (c) decoded_bytes += c->geometry.sample_bytes();
    // (Decided for every slab at once.)
    const bool all_bands = decoded_bytes <= budget_bytes,
               up_front = all_bands && decoded_bytes <= available_memory_bytes() / 2;
    for (std::size_t n = 0; n < m_stored.raw.size(); ++n) {
        const auto& c = m_stored.compressed[n];
        if (!c) {
            slabs.push_back(m_stored.raw[n]);
            m_reservations.push_back(nullptr);
            geometries.push_back(slabs.back().geometry());
            rows.push_back(geometries.back().nv);
            continue;
        }
        const std::string slab_source = fmt::format("{}: slab {}", source, n);
        validate_compressed_payload(*c, slab_source);
        auto r = std::make_shared<Reservation>(c->geometry.sample_bytes(), slab_source, all_bands, up_front);
        slabs.push_back(Slab::view(c->geometry, static_cast<const Rgba8*>(r->base), r));
        if (c->depth)
            slabs.back().set_depth(c->depth, c->depth_origin, slab_source); // depth maps are stored uncompressed
        m_reservations.push_back(std::move(r));
        geometries.push_back(c->geometry);
        int band = rows_per_band > 0 ? rows_per_band : default_rows_per_band(c->geometry);
        const int align = compressed_row_alignment(*c);
        band = (band + align - 1) / align * align;
        rows.push_back(band);
    }
    m_light_field = LightField(std::move(slabs));
    m_layout = TileLayout::row_bands(geometries, rows);
    m_last_needed.assign(m_layout.tile_count(), -1);
    m_mark.assign(m_layout.tile_count(), 0);
}

DecodedTileCache::~DecodedTileCache() = default;

std::size_t DecodedTileCache::band_bytes(std::size_t band) const {
    const TileAddress a = m_layout.locate(band);
    const TileGrid& v = m_layout.v_grid(a.slab);
    return std::size_t(v.own_end(a.ty) - v.begin(a.ty)) * std::size_t(m_light_field.slab(a.slab).geometry().nu) *
           sizeof(Rgba8);
}

void DecodedTileCache::evict(std::size_t band) {
    const TileAddress a = m_layout.locate(band);
    const Slab& slab = m_light_field.slab(a.slab);
    const Rgba8* first =
        slab.node_image(a.i, a.k) + std::size_t(m_layout.v_grid(a.slab).begin(a.ty)) * slab.geometry().nu;
    const std::size_t bytes = band_bytes(band);
    m_reservations[std::size_t(a.slab)]->release(first, bytes);
    m_last_needed[band] = -1;
    m_resident_bytes -= bytes;
}

FrameDecode DecodedTileCache::make_resident(const std::vector<std::size_t>& bands, WorkerPool& pool) {
    const auto start = std::chrono::steady_clock::now();
    FrameDecode d;
    ++m_frame;
    // The frame's bands of compressed slabs, once each; the missing ones to decode.
    std::vector<std::size_t> missing;
    std::size_t needed_bytes = 0;
    for (const std::size_t b : bands) {
        if (b >= m_mark.size() || m_mark[b]) continue;
        if (!m_reservations[std::size_t(m_layout.locate(b).slab)]) continue;
        m_mark[b] = 1;
        ++d.needed;
        needed_bytes += band_bytes(b);
        if (m_last_needed[b] < 0) missing.push_back(b);
        m_last_needed[b] = m_frame;
    }
    // Evict first (least recently needed, not needed now), so the frame's peak stays within the budget where it can.
    std::size_t after = m_resident_bytes;
    for (const std::size_t b : missing) after += band_bytes(b);
    if (after > m_budget_bytes) {
        std::vector<std::size_t> candidates;
        for (const std::size_t b : m_resident)
            if (!m_mark[b]) candidates.push_back(b);
        std::sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
            return m_last_needed[a] != m_last_needed[b] ? m_last_needed[a] < m_last_needed[b] : a < b;
        });
        for (std::size_t n = 0; n < candidates.size() && after > m_budget_bytes; ++n) {
            const std::size_t bytes = band_bytes(candidates[n]);
            evict(candidates[n]);
            after -= bytes;
            ++d.evicted;
        }
        if (d.evicted)
            m_resident.erase(std::remove_if(m_resident.begin(), m_resident.end(),
                                            [&](std::size_t b) { return m_last_needed[b] < 0; }),
                             m_resident.end());
    }
    // Commit the missing bands' pages, runs of consecutive bands (consecutive in memory) in one call each.
    std::sort(missing.begin(), missing.end());
    for (std::size_t a = 0; a < missing.size();) {
        const TileAddress first = m_layout.locate(missing[a]);
        const std::size_t slab_end = m_layout.slab_end(first.slab);
        std::size_t b = a + 1, bytes = band_bytes(missing[a]);
        while (b < missing.size() && missing[b] == missing[b - 1] + 1 && missing[b] < slab_end)
            bytes += band_bytes(missing[b++]);
        const Slab& slab = m_light_field.slab(first.slab);
        m_reservations[std::size_t(first.slab)]->commit(slab.node_image(first.i, first.k) +
                                                            std::size_t(m_layout.v_grid(first.slab).begin(first.ty)) *
                                                                slab.geometry().nu,
                                                        bytes);
        a = b;
    }
    // Decode the missing bands in parallel: each writes its own rows only.
    guided_for(pool, missing.size(), [&](std::size_t n, int) {
        const TileAddress at = m_layout.locate(missing[n]);
        const TileGrid& v = m_layout.v_grid(at.slab);
        const SlabGeometry& g = m_light_field.slab(at.slab).geometry();
        Rgba8* image = static_cast<Rgba8*>(m_reservations[std::size_t(at.slab)]->base) +
                       (std::size_t(at.k) * g.ns + at.i) * g.node_pixels();
        decode_node_rows(*m_stored.compressed[std::size_t(at.slab)], at.i, at.k, v.begin(at.ty), v.own_end(at.ty),
                         image);
    });
    for (const std::size_t b : missing) {
        m_resident.push_back(b);
        m_resident_bytes += band_bytes(b);
    }
    for (const std::size_t b : bands)
        if (b < m_mark.size()) m_mark[b] = 0;
    d.decoded = std::int64_t(missing.size());
    d.over_budget = needed_bytes > m_budget_bytes;
    d.resident_bytes = m_resident_bytes;
    d.decode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return d;
}

SlabContrast DecodedTileCache::contrast(int slab) const {
    const auto& c = m_stored.compressed[std::size_t(slab)];
    if (!c) return detail::slab_contrast(m_light_field.slab(slab));
    return detail::slab_contrast_of(c->geometry,
                                    [&](int i, int k, std::size_t n) { return decode_sample(*c, i, k, n); });
}

} // namespace lumigraph
