// SPDX-License-Identifier: MIT
// A CLI command run on every rank of an MPI job, with the job's error rule.
#pragma once

#include "lumigraph/distributed/mpi_world.h"

#include <functional>

namespace lumigraph::cli {

/// Initialises MPI and runs `body` on this rank. A failure every rank agreed on (AgreedError) is reported once, by
/// rank 0, and every rank exits 1. Any other failure ends the whole
/// job at once, printing one line naming this rank (the other ranks may be waiting for it in a collective).
void run_mpi_job(const std::function<void(const MpiWorld&)>& body);

} // namespace lumigraph::cli
