// SPDX-License-Identifier: MIT
// Reduce-scatter of row bands, band resolve, gather to rank 0.
#include "lumigraph/distributed/sum_compositor.h"

#include "lumigraph/core/error.h"
#include "lumigraph/distributed/mpi_communicators.h"

#include <mpi.h>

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

CompositeTimes composite_sums(const MpiWorld& world, const SumImage& sums, Image& out) {
    using clock = std::chrono::steady_clock;
    CompositeTimes t;
    const int ranks = world.size(), me = world.rank();
    MPI_Comm comm = world.communicators().compositing;
    const std::size_t row_words = sums.row_words();
    if (std::size_t(sums.height) * row_words > std::size_t(std::numeric_limits<int>::max()))
        fail("distributed compositing: an image of {} words exceeds MPI's int counts", sums.height * row_words);
    std::vector<int> first_row = std::vector<int>(std::size_t(ranks) + 1);
    for (int r = 0; r <= ranks; ++r) first_row[std::size_t(r)] = int(std::int64_t(sums.height) * r / ranks);
    auto rows_of = [&](int r) { return first_row[std::size_t(r) + 1] - first_row[std::size_t(r)]; };

    // Sum the bands: rank r receives the total of rows first_row[r] .. first_row[r + 1].
    const auto start = clock::now();
    std::vector<int> counts = std::vector<int>(std::size_t(ranks));
    for (int r = 0; r < ranks; ++r) counts[std::size_t(r)] = rows_of(r) * int(row_words);
    std::vector<std::uint32_t> band = std::vector<std::uint32_t>(std::size_t(counts[std::size_t(me)]));
    check_mpi(MPI_Reduce_scatter(sums.words.data(), band.data(), counts.data(), MPI_UINT32_T, MPI_SUM, comm),
              "MPI_Reduce_scatter");
    t.reduce_ms = ms_since(start);
    t.bytes_sent += (sums.words.size() - band.size()) * sizeof(std::uint32_t);

    // Resolve this band.
    const auto resolve_start = clock::now();
    std::vector<Rgba8> pixels = std::vector<Rgba8>(std::size_t(rows_of(me)) * std::size_t(sums.width));
    t.covered = pixels.empty() ? 0 : resolve_sum_rows(sums, band.data(), rows_of(me), pixels.data());
    t.resolve_ms = ms_since(resolve_start);

    // Gather the resolved bands (and the covered counts) to rank 0.
    const auto gather_start = clock::now();
    std::vector<int> pixel_counts(std::size_t(ranks), 0), displacements(std::size_t(ranks), 0);
    for (int r = 0; r < ranks; ++r) {
        pixel_counts[std::size_t(r)] = rows_of(r) * sums.width;
        displacements[std::size_t(r)] = first_row[std::size_t(r)] * sums.width;
    }
    if (me == 0 && (out.width() != sums.width || out.height() != sums.height)) out = Image(sums.width, sums.height);
    check_mpi(MPI_Gatherv(pixels.data(), int(pixels.size()), MPI_UINT32_T, me == 0 ? out.data() : nullptr,
                          pixel_counts.data(), displacements.data(), MPI_UINT32_T, 0, comm),
              "MPI_Gatherv");
    std::int64_t covered = 0;
    check_mpi(MPI_Reduce(&t.covered, &covered, 1, MPI_INT64_T, MPI_SUM, 0, comm), "MPI_Reduce");
    if (me == 0) t.covered = covered;
    t.gather_ms = ms_since(gather_start);
    if (me != 0) t.bytes_sent += pixels.size() * sizeof(Rgba8);
    return t;
}

} // namespace lumigraph
