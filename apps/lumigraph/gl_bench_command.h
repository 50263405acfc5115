// SPDX-License-Identifier: MIT
// `lumigraph bench gl`: the paper's tables 2-5; called by the bench subcommand.
#pragma once

#include "lumigraph/render/tiled/gl_options.h"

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
    // On a real light field instead of the paper's synthesized data sets:
    std::string light_field;                                      ///< container; empty: the paper's tables
    std::string path_file;                                        ///< camera path JSON, or
    std::string camera_file;                                      ///< one camera (JSON), rendered `frames` times
    int frames = 50;                                              ///< frames of the one camera
    std::vector<int> tiles{1};                                    ///< tile counts (columns)
    std::vector<int> texture_filters{GlOptions{}.texture_filter}; ///< GlOptions::texture_filter values (rows)
};

void run_gl_bench(const GlBenchArgs& args);

} // namespace lumigraph::cli
