// SPDX-License-Identifier: MIT
// A cap on the SIMD target the rt and sw kernels dispatch to, from the environment: to test every target a host
// runs, and to measure what each one gains.
#pragma once

#include <string>
#include <vector>

namespace lumigraph {

/// The environment variable LUMIGRAPH_SIMD=NAME (a Highway target name, any case: AVX3, AVX2, SSE4, SSSE3, SCALAR)
/// caps the target the rt and sw kernels dispatch to at the best one compiled in and supported by the CPU that is
/// not better than NAME. Unset or empty: the best. Read once per process, by the first rt or sw renderer (before
/// its workers run); throws lumigraph::Error naming the variable, the value and the known names if NAME is unknown.
void apply_simd_limit_from_environment();

/// The SIMD targets the kernels were compiled for, best first ("AVX3", "AVX2", ..., "SCALAR").
std::vector<std::string> compiled_simd_targets();

} // namespace lumigraph
