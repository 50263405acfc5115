// SPDX-License-Identifier: MIT
// `lumigraph bench gl`: the paper's tables 2-5; called by the bench subcommand.
#pragma once

#include <string>
#include <vector>

namespace lumigraph::cli {

struct GlBenchArgs {
    std::string basis = "bilinear";
    double scale = 1.0; ///< shrinks node counts and UV sizes of the paper's data sets
    int views = 352;    ///< cameras of the replayed path (the paper's 352)
    int size = 512;     ///< window side in pixels (the paper's 512)
    std::vector<int> pipes{1, 2, 4, 8};
    double cache_mb = 64; ///< per pipe, MiB
    int threads = 0;      ///< compositing threads (0 = all cores)
};

void run_gl_bench(const GlBenchArgs& args);

} // namespace lumigraph::cli
