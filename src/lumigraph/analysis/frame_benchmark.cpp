// SPDX-License-Identifier: MIT
// Frame-rate measurement and the paper's Table 1.
#include "lumigraph/analysis/frame_benchmark.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sched.h>
#include <set>
#include <thread>

namespace lumigraph {

std::vector<BenchmarkView> benchmark_views(int width, int height) {
    const Camera paper = benchmark_camera(width, height);
    // Rolled by 30 degrees, the film's square must shrink by cos 30 + sin 30 to stay inside the UV square.
    const double roll = 30.0 * std::numbers::pi / 180.0;
    const double half = std::atan(std::tan(18.0 * std::numbers::pi / 180.0) / (std::cos(roll) + std::sin(roll)));
    const Camera rolled = Camera::look_at(paper.eye, {0, 0, 0}, {-std::sin(roll), std::cos(roll), 0},
                                          2 * half * 180.0 / std::numbers::pi, width, height);
    // Off the axis by 0.4 and 0.25 in x and y, looking at (0.1, -0.05, 0): a 24 degree frustum stays inside the UV
    // square and the ST node grid.
    const Camera off_axis = Camera::look_at({0.4, 0.25, paper.eye.z}, {0.1, -0.05, 0}, {0, 1, 0}, 24, width, height);
    return {{"benchmark", paper}, {"rolled", rolled}, {"off-axis", off_axis}};
}

FrameBenchResult benchmark_frames(Renderer& renderer, const Camera& camera, Basis basis, int threads, int frames,
                                  int warmup) {
    Image image;
    for (int i = 0; i < warmup; ++i) renderer.render(camera, image);
    std::vector<double> fps;
    std::map<std::string, std::vector<double>> counters;
    std::vector<std::string> order;
    FrameStats last;
    for (int i = 0; i < frames; ++i) {
        last = renderer.render(camera, image);
        fps.push_back(1000.0 / std::max(1e-6, last.milliseconds));
        for (const auto& [name, value] : last.counters.entries()) {
            if (!counters.count(name)) order.push_back(name);
            counters[name].push_back(value);
        }
    }
    std::sort(fps.begin(), fps.end());
    FrameBenchResult r;
    for (const std::string& name : order) r.counters.add(name, median(std::move(counters[name])));
    const double vectors = last.counters.get("simd_vectors");
    if (vectors > 0) r.windowed_fraction = last.counters.get("windowed_vectors") / vectors;
    r.method = renderer.method();
    r.basis = basis;
    r.width = camera.width;
    r.height = camera.height;
    r.threads = threads;
    r.frames = frames;
    r.fps_median = fps[fps.size() / 2];
    r.fps_min = fps.front();
    r.fps_max = fps.back();
    return r;
}

namespace {
nlohmann::json counters_json(const FrameCounters& counters) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, value] : counters.entries()) j[name] = value;
    return j;
}
} // namespace

nlohmann::json to_json(const std::vector<FrameBenchResult>& results) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : results)
        j.push_back({{"method", r.method},
                     {"view", r.view},
                     {"basis", basis_name(r.basis)},
                     {"width", r.width},
                     {"height", r.height},
                     {"threads", r.threads},
                     {"frames", r.frames},
                     {"fps_median", r.fps_median},
                     {"fps_min", r.fps_min},
                     {"fps_max", r.fps_max},
                     {"counters", counters_json(r.counters)}});
    return j;
}

namespace {

/// Paper Table 1 (SGI Origin 2000, 250 MHz R10000): frames/s by method, size and CPU count.
double paper_table1(const std::string& method, int size, int cpus) {
    static const std::map<std::pair<std::string, int>, std::map<int, double>> table = {
        {{"rt", 512}, {{1, 1.24}, {2, 2.46}, {4, 4.78}, {8, 9.56}, {16, 19.11}, {30, 36.65}}},
        {{"sw", 512}, {{1, 2.18}, {2, 4.31}, {4, 8.35}, {8, 16.56}, {16, 32.77}, {30, 58.88}}},
        {{"rt", 1024}, {{1, 0.32}, {2, 0.63}, {4, 1.25}, {8, 2.51}, {16, 4.97}, {30, 9.58}}},
        {{"sw", 1024}, {{1, 0.56}, {2, 1.12}, {4, 2.20}, {8, 4.77}, {16, 9.28}, {30, 15.97}}},
    };
    const auto it = table.find({method, size});
    if (it == table.end()) return 0;
    const auto jt = it->second.find(cpus);
    return jt == it->second.end() ? 0 : jt->second;
}

} // namespace

std::string format_table1(const std::vector<FrameBenchResult>& results) {
    std::set<int> sizes, threads;
    std::vector<std::string> methods;
    for (const auto& r : results) {
        sizes.insert(r.width);
        threads.insert(r.threads);
        if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
    }
    std::string out = "Table 1: frames per second, median of each cell's frames: ours (paper's SGI Origin 2000)\n";
    const auto paper_view = [](const FrameBenchResult& r) { return r.view == "benchmark"; };
    for (int size : sizes) {
        out += fmt::format("{:>7}", fmt::format("{}^2", size));
        for (int t : threads) out += fmt::format("  {:>22}", fmt::format("{} thread{}", t, t == 1 ? "" : "s"));
        out += fmt::format("  {:>8}\n", "paper 30");
        for (const std::string& m : methods) {
            std::string basis;
            out += fmt::format("{:>7}", m == "rt" ? "RT" : m == "sw" ? "SW" : m);
            for (int t : threads) {
                const auto it = std::find_if(results.begin(), results.end(), [&](const FrameBenchResult& r) {
                    return paper_view(r) && r.method == m && r.width == size && r.threads == t;
                });
                if (it == results.end()) {
                    out += fmt::format("  {:>22}", "-");
                    continue;
                }
                basis = basis_name(it->basis);
                const double paper = paper_table1(m, size, t);
                out += fmt::format("  {:>22}", paper > 0 ? fmt::format("{:.1f} ({:.2f})", it->fps_median, paper)
                                                         : fmt::format("{:.1f} (-)", it->fps_median));
            }
            out += fmt::format("  {:>8.2f}   [{}]\n", paper_table1(m, size, 30), basis);
        }
    }
    return out;
}

std::string format_view_rates(const std::vector<FrameBenchResult>& results) {
    std::string out;
    for (const FrameBenchResult& r : results) {
        if (r.view == "benchmark") continue;
        const auto base = std::find_if(results.begin(), results.end(), [&](const FrameBenchResult& b) {
            return b.view == "benchmark" && b.method == r.method && b.width == r.width && b.threads == r.threads;
        });
        out += fmt::format("  {} {} view {}^2 {} thread{}: median {:.1f} fps", r.method, r.view, r.width, r.threads,
                           r.threads == 1 ? "" : "s", r.fps_median);
        if (base != results.end() && base->fps_median > 0)
            out += fmt::format(" = {:.0f}% of the benchmark view's", 100 * r.fps_median / base->fps_median);
        out += fmt::format("; {:.0f}% of SIMD vectors fetched by windows\n", 100 * r.windowed_fraction);
    }
    return out;
}

std::vector<int> allowed_cpus() {
    std::vector<int> cpus;
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &set)) cpus.push_back(c);
    return cpus;
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
            return line.substr(std::min(line.size(), line.find(':') + 2));
    return "unknown CPU";
}

std::string machine_description() {
    return fmt::format("{}, {} hardware threads", cpu_model(), std::thread::hardware_concurrency());
}

} // namespace lumigraph
