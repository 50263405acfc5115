# SPDX-License-Identifier: MIT
# Google Benchmark micro-benchmarks (build/bin/*_bench); the paper's tables come from `lumigraph bench`.
find_package(benchmark REQUIRED)
add_executable(rt_bench rt_bench.cpp)
target_link_libraries(rt_bench PRIVATE lumigraph::lumigraph lumigraph_warnings benchmark::benchmark)
