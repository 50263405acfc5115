// SPDX-License-Identifier: MIT
// The communicators of an MpiWorld (for the distributed sources only: it includes mpi.h).
#pragma once

#include "lumigraph/distributed/mpi_world.h"

#include <mpi.h>

namespace lumigraph {

struct MpiWorld::Communicators {
    MPI_Comm control = MPI_COMM_WORLD;    ///< agreement, the renderer's set-up, per-frame timings
    MPI_Comm compositing = MPI_COMM_NULL; ///< SumCompositor only (a duplicate of MPI_COMM_WORLD)
};

} // namespace lumigraph
