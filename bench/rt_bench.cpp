// SPDX-License-Identifier: MIT
// Micro-benchmarks of the rt method: one frame of the paper's benchmark view per basis, size and thread count.
#include "lumigraph/render/cpu/rt_renderer.h"

#include <benchmark/benchmark.h>

#include <memory>

using namespace lumigraph;

namespace {

/// The paper's benchmark slab filled with a pattern; reconstruction cost does not depend on the values.
const LightField& benchmark_light_field() {
    static const LightField lf = [] {
        Slab s = Slab::allocate(benchmark_slab_geometry(32, 32, 256, 256));
        for (int k = 0; k < 32; ++k)
            for (int i = 0; i < 32; ++i) {
                Rgba8* p = s.mutable_node_image(i, k);
                for (int j = 0; j < 256 * 256; ++j)
                    p[j] = {std::uint8_t(j), std::uint8_t(j >> 8), std::uint8_t(i * 8), 255};
            }
        std::vector<Slab> slabs;
        slabs.push_back(std::move(s));
        return LightField(std::move(slabs));
    }();
    return lf;
}

void rt_frame(benchmark::State& state) {
    const Basis basis = Basis(state.range(0));
    const int size = int(state.range(1));
    WorkerPool pool(int(state.range(2)));
    RtRenderer renderer(benchmark_light_field(), {basis, {}}, pool);
    const Camera camera = benchmark_camera(size, size);
    Image out;
    for (auto _ : state) renderer.render(camera, out);
    state.SetItemsProcessed(state.iterations() * size * size);
    state.SetLabel(basis_name(basis));
}

} // namespace

BENCHMARK(rt_frame)
    ->ArgsProduct({{int(Basis::constant), int(Basis::linear), int(Basis::bilinear), int(Basis::cubic)},
                   {512, 1024},
                   {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
