// SPDX-License-Identifier: MIT
#include "viewer/motion_resolution.h"

namespace lumigraph::viewer {

int MotionResolution::divisor(const std::string& key, bool moving) const {
    if (!moving) return 1;
    const auto it = m_full_ms.find(key);
    // Nothing measured yet: start at half size, which the first frame then corrects.
    if (it == m_full_ms.end()) return 2;
    int d = 1;
    while (d < 8 && it->second / (d * d) > budget_ms) d *= 2;
    return d;
}

void MotionResolution::observe(const std::string& key, int divisor, double ms) {
    m_full_ms[key] = ms * divisor * divisor;
}

} // namespace lumigraph::viewer
