// SPDX-License-Identifier: MIT
// The median of a sample, as the benchmarks, the CLI's reports and the importers take it.
#pragma once

#include <vector>

namespace lumigraph {

/// The middle of `values` once sorted: the upper of the two middle ones for an even count, so always one of the
/// values (a frame's own time, in timing reports); 0 for none.
double median(std::vector<double> values);

} // namespace lumigraph
