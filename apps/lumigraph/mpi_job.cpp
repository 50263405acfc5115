// SPDX-License-Identifier: MIT
// The MPI job wrapper of `render --distributed` and `bench mpi`.
#include "mpi_job.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

namespace lumigraph::cli {

void run_mpi_job(const std::function<void(const MpiWorld&)>& body) {
    bool failed = false;
    {
        MpiWorld world;
        try {
            body(world);
        } catch (const AgreedError& e) {
            // Rank 0 prints the line before any rank exits (mpirun ends the job at the first non-zero exit).
            if (world.rank() == 0) {
                std::fprintf(stderr, "lumigraph: %s\n", e.what());
                std::fflush(stderr);
            }
            failed = true;
            world.barrier();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "lumigraph: rank %d: %s\n", world.rank(), e.what());
            std::fflush(stderr);
            world.abort(1);
        }
    } // MPI_Finalize on every rank
    if (failed) std::exit(1);
}

} // namespace lumigraph::cli
