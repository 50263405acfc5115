// SPDX-License-Identifier: MIT
// nth_element: linear, and the value it returns is one of the sample's.
#include "lumigraph/core/median.h"

#include <algorithm>
#include <cstddef>

namespace lumigraph {

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

} // namespace lumigraph
