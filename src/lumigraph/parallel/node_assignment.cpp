// SPDX-License-Identifier: MIT
// Hilbert-curve node assignment.
#include "lumigraph/parallel/node_assignment.h"

#include "lumigraph/parallel/hilbert.h"

#include <algorithm>
#include <cstdint>

namespace lumigraph {

std::vector<std::vector<int>> hilbert_node_assignment(const std::vector<SlabGeometry>& slabs, int parts) {
    std::vector<std::vector<int>> out;
    for (const SlabGeometry& g : slabs) {
        std::vector<int> rank = hilbert_ranks(g.ns, g.nt);
        for (int& r : rank) r %= parts;
        out.push_back(std::move(rank));
    }
    return out;
}

std::vector<std::vector<int>> sample_balanced_node_assignment(const std::vector<SlabGeometry>& slabs, int parts) {
    std::vector<std::uint64_t> load(std::size_t(parts), 0);
    std::vector<std::vector<int>> out;
    for (const SlabGeometry& g : slabs) {
        const int first = int(std::min_element(load.begin(), load.end()) - load.begin());
        std::vector<int> rank = hilbert_ranks(g.ns, g.nt);
        for (int& r : rank) {
            r = (r + first) % parts;
            load[std::size_t(r)] += g.node_pixels();
        }
        out.push_back(std::move(rank));
    }
    return out;
}

} // namespace lumigraph
