// SPDX-License-Identifier: MIT
// The widened ST basis of an aperture, in double precision.
#include "lumigraph/lightfield/aperture_kernel.h"

#include <map>
#include <utility>

namespace lumigraph {

void aperture_st_weights(Basis basis, double scale, double sigma, double tau, int ns, int nt,
                         std::vector<NodeWeight>& out) {
    out.clear();
    const double reach = basis_radius(basis) * scale;
    const int i0 = int(std::floor(sigma - reach)), i1 = int(std::ceil(sigma + reach));
    const int k0 = int(std::floor(tau - reach)), k1 = int(std::ceil(tau + reach));
    std::map<std::pair<int, int>, double> folded;
    double total = 0;
    for (int k = k0; k <= k1; ++k)
        for (int i = i0; i <= i1; ++i) {
            const double w = basis_profile(basis, (sigma - i) / scale, (tau - k) / scale);
            if (!(w > 0)) continue;
            folded[{std::clamp(k, 0, nt - 1), std::clamp(i, 0, ns - 1)}] += w;
            total += w;
        }
    for (const auto& [node, w] : folded) out.push_back({node.second, node.first, float(w / total)});
}

} // namespace lumigraph
