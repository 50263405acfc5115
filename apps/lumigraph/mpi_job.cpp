// SPDX-License-Identifier: MIT
// The MPI job wrapper of `render --distributed` and `bench mpi`.
#include "mpi_job.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

namespace lumigraph::cli {

void run_mpi_job(const std::function<void(const MpiWorld&)>& body) {
    std::optional<std::string> agreed;
    int rank = 0;
    {
        MpiWorld world;
        rank = world.rank();
        try {
            body(world);
        } catch (const AgreedError& e) {
            agreed = e.what();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "lumigraph: rank %d: %s\n", world.rank(), e.what());
            std::fflush(stderr);
            world.abort(1);
        }
    } // MPI_Finalize on every rank
    if (!agreed) return;
    if (rank == 0) throw Error(*agreed);
    std::exit(1);
}

} // namespace lumigraph::cli
