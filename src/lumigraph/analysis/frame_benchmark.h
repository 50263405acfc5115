// SPDX-License-Identifier: MIT
// Frame-rate measurement of a renderer (median of repeated frames) and the paper's Table 1 layout.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/median.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/render/renderer.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace lumigraph {

struct FrameBenchResult {
    std::string method;
    std::string view = "benchmark"; ///< which of benchmark_views()
    Basis basis = Basis::bilinear;
    int width = 0, height = 0, threads = 0, frames = 0;
    double fps_median = 0, fps_min = 0, fps_max = 0;
    double windowed_fraction = 0; ///< share of SIMD vectors that fetched by windows (counters of rt, sw), else 0
    FrameCounters counters;       ///< the median of each of the method's counters over the measured frames
};

/// A named view of the paper's benchmark slab.
struct BenchmarkView {
    std::string name;
    Camera camera;
};

/// The views `bench` measures, every pixel covered by the benchmark slab: "benchmark" (the paper's Table 1 view),
/// "rolled" (the same eye rolled 30 degrees about its axis, narrowed to stay inside the UV square) and "off-axis"
/// (the eye moved off the axis, looking at a point off the centre).
std::vector<BenchmarkView> benchmark_views(int width, int height);

/// Renders `camera` `warmup` times unmeasured, then `frames` times; frames/s from each frame's own time.
FrameBenchResult benchmark_frames(Renderer& renderer, const Camera& camera, Basis basis, int threads, int frames,
                                  int warmup = 3);

/// {"method","basis","width","height","threads","frames","fps_median","fps_min","fps_max","counters":{...}} per
/// result.
nlohmann::json to_json(const std::vector<FrameBenchResult>& results);

/// The paper's Table 1 layout (rows per method, columns per thread count, 512^2 and 1024^2 blocks) with our medians
/// beside the paper's SGI Origin 2000 figures for the same CPU counts; results of the benchmark view only.
std::string format_table1(const std::vector<FrameBenchResult>& results);

/// One line per result of another view than the benchmark one: its rate and its share of the benchmark view's rate
/// for the same method, size and threads.
std::string format_view_rates(const std::vector<FrameBenchResult>& results);

/// The CPUs this process may run on (its affinity mask), ascending.
std::vector<int> allowed_cpus();

/// The CPU model as /proc/cpuinfo names it ("unknown CPU" where it does not).
std::string cpu_model();

/// One line on the machine: CPU model, hardware threads.
std::string machine_description();

} // namespace lumigraph
