// SPDX-License-Identifier: MIT
// Reduce-scatter of row bands, band resolve, gather to rank 0.
#include "lumigraph/distributed/sum_compositor.h"

#include "lumigraph/core/error.h"
#include "lumigraph/distributed/mpi_communicators.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

namespace lumigraph {

namespace {
void check_mpi(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    fail("distributed compositing: {} failed: {}", what, std::string(text, std::size_t(length)));
}
double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
} // namespace

CompositeTimes SumCompositor::composite(const MpiWorld& world, const SumImage& sums, Image& out) {
    using clock = std::chrono::steady_clock;
    CompositeTimes t;
    const int ranks = world.size(), me = world.rank();
    MPI_Comm comm = world.communicators().compositing;
    // rt's coverage plane (q15, 3 planes) is the slab rule's, the same on every rank of one job (they run one SIMD
    // target, as bit-identical sums need anyway): it is read from this rank's own sums, not summed, so a frame moves
    // 8 bytes a pixel instead of 12.
    const bool alone = ranks == 1; // the total is this rank's own sums: nothing to pack or reduce
    const bool own_coverage = !alone && sums.form == SumForm::q15 && sums.planes == 3;
    const std::size_t w = std::size_t(sums.width);
    const std::size_t summed_words = (own_coverage ? 2 : std::size_t(sums.planes)) * w; // of a row
    if (std::size_t(sums.height) * summed_words > std::size_t(std::numeric_limits<int>::max()))
        fail("distributed compositing: an image of {} words exceeds MPI's int counts", sums.height * summed_words);
    std::vector<int> first_row = std::vector<int>(std::size_t(ranks) + 1);
    for (int r = 0; r <= ranks; ++r) first_row[std::size_t(r)] = int(std::int64_t(sums.height) * r / ranks);
    auto rows_of = [&](int r) { return first_row[std::size_t(r) + 1] - first_row[std::size_t(r)]; };
    const int my_rows = rows_of(me), my_first = first_row[std::size_t(me)];

    // Sum the bands: rank r receives the total of rows first_row[r] .. first_row[r + 1].
    const auto start = clock::now();
    const std::uint32_t* band = sums.words.data();
    if (!alone) {
        const std::uint32_t* send = sums.words.data();
        if (own_coverage) {
            m_send.resize(std::size_t(sums.height) * summed_words);
            for (int y = 0; y < sums.height; ++y)
                std::copy_n(sums.row(y), summed_words, m_send.data() + std::size_t(y) * summed_words);
            send = m_send.data();
        }
        std::vector<int> counts = std::vector<int>(std::size_t(ranks));
        for (int r = 0; r < ranks; ++r) counts[std::size_t(r)] = rows_of(r) * int(summed_words);
        m_band.resize(std::size_t(counts[std::size_t(me)]));
        check_mpi(MPI_Reduce_scatter(send, m_band.data(), counts.data(), MPI_UINT32_T, MPI_SUM, comm),
                  "MPI_Reduce_scatter");
        t.bytes_sent += (std::size_t(sums.height) * summed_words - m_band.size()) * sizeof(std::uint32_t);
        band = m_band.data();
    }
    t.reduce_ms = ms_since(start);

    // Resolve this band.
    const auto resolve_start = clock::now();
    m_pixels.resize(std::size_t(my_rows) * w);
    if (!m_pixels.empty()) {
        SumImage layout{sums.form, sums.planes, sums.width, sums.height, sums.background, {}};
        if (own_coverage) layout.planes = 2; // every pixel covered; the coverage is applied below
        t.covered = resolve_sum_rows(layout, band, my_rows, m_pixels.data());
        if (own_coverage) {
            t.covered = 0;
            for (int y = 0; y < my_rows; ++y) {
                const std::uint32_t* coverage = sums.row(my_first + y) + 2 * w;
                Rgba8* dst = m_pixels.data() + std::size_t(y) * w;
                for (std::size_t x = 0; x < w; ++x) {
                    if (coverage[x])
                        ++t.covered;
                    else
                        dst[x] = sums.background;
                }
            }
        }
    }
    t.resolve_ms = ms_since(resolve_start);

    // Gather the resolved bands (and the covered counts) to rank 0.
    const auto gather_start = clock::now();
    std::vector<int> pixel_counts(std::size_t(ranks), 0), displacements(std::size_t(ranks), 0);
    for (int r = 0; r < ranks; ++r) {
        pixel_counts[std::size_t(r)] = rows_of(r) * sums.width;
        displacements[std::size_t(r)] = first_row[std::size_t(r)] * sums.width;
    }
    if (me == 0 && (out.width() != sums.width || out.height() != sums.height)) out = Image(sums.width, sums.height);
    check_mpi(MPI_Gatherv(m_pixels.data(), int(m_pixels.size()), MPI_UINT32_T, me == 0 ? out.data() : nullptr,
                          pixel_counts.data(), displacements.data(), MPI_UINT32_T, 0, comm),
              "MPI_Gatherv");
    std::int64_t covered = 0;
    check_mpi(MPI_Reduce(&t.covered, &covered, 1, MPI_INT64_T, MPI_SUM, 0, comm), "MPI_Reduce");
    if (me == 0) t.covered = covered;
    t.gather_ms = ms_since(gather_start);
    if (me != 0) t.bytes_sent += m_pixels.size() * sizeof(Rgba8);
    return t;
}

} // namespace lumigraph
