// SPDX-License-Identifier: MIT
// Reduce-scatter of row bands around a ring, band resolve, gather to rank 0.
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

CompositeTimes SumCompositor::composite(const MpiWorld& world, SumImage& sums, Image& out) {
    using clock = std::chrono::steady_clock;
    CompositeTimes t;
    const int ranks = world.size(), me = world.rank();
    MPI_Comm comm = world.communicators().compositing;
    // rt's coverage bytes are the slab rule's, the same on every rank of one job (they run one SIMD target, as
    // bit-identical sums need anyway): each rank reads its band's from its own sums; only the words are summed.
    const std::size_t w = std::size_t(sums.width), row_words = sums.row_words();
    if (!sums.coverage.empty() && sums.coverage.size() != w * std::size_t(sums.height))
        fail("distributed compositing: {} coverage bytes for a {}x{} image", sums.coverage.size(), sums.width,
             sums.height);
    if (std::size_t(sums.height) * row_words > std::size_t(std::numeric_limits<int>::max()))
        fail("distributed compositing: an image of {} words exceeds MPI's int counts", sums.height * row_words);
    std::vector<int> first_row = std::vector<int>(std::size_t(ranks) + 1);
    for (int r = 0; r <= ranks; ++r) first_row[std::size_t(r)] = int(std::int64_t(sums.height) * r / ranks);
    auto rows_of = [&](int r) { return first_row[std::size_t(r) + 1] - first_row[std::size_t(r)]; };
    const int my_rows = rows_of(me), my_first = first_row[std::size_t(me)];

    // Sum the bands in place, around a ring: at step k rank r sends its partial sum of band r - k - 1 to rank r + 1
    // and adds rank r - 1's partial of band r - k - 2 into its own rows, so after N - 1 steps its own band r holds
    // every rank's sum. One band's receive buffer is all it needs beside the sums (MPI_Reduce_scatter, used before,
    // allocated a frame's worth of temporaries per call, and the sums had to be packed for it).
    const auto start = clock::now();
    if (ranks > 1) {
        int most_rows = 0;
        for (int r = 0; r < ranks; ++r) most_rows = std::max(most_rows, rows_of(r));
        m_band.resize(std::size_t(most_rows) * row_words);
        const int next = (me + 1) % ranks, previous = (me + ranks - 1) % ranks;
        for (int k = 0; k < ranks - 1; ++k) {
            const int send_band = (me - k - 1 + 2 * ranks) % ranks, receive_band = (me - k - 2 + 2 * ranks) % ranks;
            const int send_words = rows_of(send_band) * int(row_words);
            const int receive_words = rows_of(receive_band) * int(row_words);
            check_mpi(MPI_Sendrecv(sums.row(first_row[std::size_t(send_band)]), send_words, MPI_UINT32_T, next, k,
                                   m_band.data(), receive_words, MPI_UINT32_T, previous, k, comm, MPI_STATUS_IGNORE),
                      "MPI_Sendrecv");
            add_sum_words(m_band.data(), sums.row(first_row[std::size_t(receive_band)]), std::size_t(receive_words));
            t.bytes_sent += std::size_t(send_words) * sizeof(std::uint32_t);
        }
    }
    t.reduce_ms = ms_since(start);

    // Resolve this band, with its coverage where the sums have one.
    const auto resolve_start = clock::now();
    m_pixels.resize(std::size_t(my_rows) * w);
    const std::uint8_t* coverage = sums.coverage.empty() ? nullptr : sums.coverage.data() + std::size_t(my_first) * w;
    if (!m_pixels.empty()) t.covered = resolve_sum_rows(sums, sums.row(my_first), coverage, my_rows, m_pixels.data());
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
