// SPDX-License-Identifier: MIT
// `lumigraph bench mpi` (under mpirun): distributed frames/s and where a frame's time goes, per rank count.
#pragma once

#include <string>

namespace lumigraph::cli {

struct MpiBenchArgs {
    std::string light_field; ///< empty: rank 0 synthesizes the plane scene at 32x32x256x256 into a temporary file
    std::string method = "rt";
    std::string basis = "bilinear";
    int frames = 20;
    int size = 512;
    int threads = 1;
    bool json = false;
};

/// Renders `frames` benchmark views across the job's ranks and prints (rank 0) the medians of the frame time, the
/// render, compositing and gather times (slowest rank), the largest resident set of any rank, and the compositing of
/// a 1024^2 frame of rt's sums alone.
void run_mpi_bench(const MpiBenchArgs& args);

} // namespace lumigraph::cli
