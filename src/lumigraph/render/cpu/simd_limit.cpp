// SPDX-License-Identifier: MIT
// LUMIGRAPH_SIMD: Highway's DisableTargets with every target better than the one named.
#include "lumigraph/render/cpu/simd_limit.h"

#include "lumigraph/core/error.h"

#include <fmt/format.h>
#include <hwy/highway.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <mutex>

namespace lumigraph {
namespace {

// Highway gives better targets lower bits; this TU sees the same HWY_TARGETS as the kernels' (same flags).
std::vector<std::int64_t> compiled_target_bits() {
    std::vector<std::int64_t> bits;
    for (std::int64_t bit = 1; bit > 0; bit <<= 1)
        if (HWY_TARGETS & bit) bits.push_back(bit);
    return bits;
}

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

void apply_limit() {
    const char* value = std::getenv("LUMIGRAPH_SIMD");
    if (!value || !*value) return;
    const std::string wanted = upper(value);
    for (const std::int64_t bit : compiled_target_bits())
        if (wanted == hwy::TargetName(bit)) {
            hwy::DisableTargets(bit - 1); // every better target; the next dispatch chooses again
            return;
        }
    fail("LUMIGRAPH_SIMD={}: not a SIMD target this build has (it has {})", value,
         fmt::join(compiled_simd_targets(), ", "));
}

} // namespace

void apply_simd_limit_from_environment() {
    static std::once_flag once;
    static std::string error;
    std::call_once(once, [] {
        try {
            apply_limit();
        } catch (const Error& e) {
            error = e.what();
        }
    });
    if (!error.empty()) fail("{}", error); // every renderer made in this process is refused the same way
}

std::vector<std::string> compiled_simd_targets() {
    std::vector<std::string> names;
    for (const std::int64_t bit : compiled_target_bits()) names.emplace_back(hwy::TargetName(bit));
    return names;
}

} // namespace lumigraph
