// SPDX-License-Identifier: MIT
// The options rt and sw share: both run the same SIMD reconstruction (node_sums-inl.h).
#pragma once

#include "lumigraph/render/method_options.h"

namespace lumigraph::detail {

/// "windows": fetch a SIMD vector's texels by two row loads and permutes where they fit (node_sums-inl.h), and
/// take sw's separable warp where it applies; 0: gathers and the general warp only (to see what windows gain).
inline OptionSpec texel_windows_option() {
    return {
        "windows", "rt, sw: 1 = fetch texels by windows where they fit, 0 = gathers only", OptionSpec::Kind::flag, 1, 0,
        1};
}

} // namespace lumigraph::detail
