// SPDX-License-Identifier: MIT
#include "simd_targets.h"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cstdint>
#include <vector>

namespace lumigraph::test {

void for_each_simd_target(const std::function<void(const std::string&)>& body) {
    const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
    ASSERT_FALSE(targets.empty());
    for (const std::int64_t t : targets) {
        hwy::SetSupportedTargetsForTest(t);
        const std::string name = hwy::TargetName(t);
        SCOPED_TRACE(name);
        body(name);
    }
    hwy::SetSupportedTargetsForTest(0);
}

} // namespace lumigraph::test
