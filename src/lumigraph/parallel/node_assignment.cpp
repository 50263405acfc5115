// SPDX-License-Identifier: MIT
// Hilbert-curve node assignment.
#include "lumigraph/parallel/node_assignment.h"

#include "lumigraph/parallel/hilbert.h"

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

} // namespace lumigraph
