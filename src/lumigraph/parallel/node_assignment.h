// SPDX-License-Identifier: MIT
// Which worker (pipe, process) owns which ST node: nodes dealt along a Hilbert curve (paper 4.2), so every share is
// spread over the whole grid and each worker's nodes are close together along the curve.
#pragma once

#include "lumigraph/lightfield/slab.h"

#include <vector>

namespace lumigraph {

/// Which of `parts` workers owns node (i, k) of each slab: its Hilbert rank modulo `parts` ([slab][k * ns + i]).
std::vector<std::vector<int>> hilbert_node_assignment(const std::vector<SlabGeometry>& slabs, int parts);

/// The same deal balanced in samples over all slabs (distributed rendering: a rank's memory is its nodes' samples):
/// each slab's nodes dealt round-robin along its Hilbert curve, starting at the part holding the fewest samples so
/// far, so that no two parts differ by more than one node image per slab.
std::vector<std::vector<int>> sample_balanced_node_assignment(const std::vector<SlabGeometry>& slabs, int parts);

} // namespace lumigraph
