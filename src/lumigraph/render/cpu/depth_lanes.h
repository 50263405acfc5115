// SPDX-License-Identifier: MIT
// The depth path many rays at a time: rays inside a surface in SIMD lanes, the others through the per-ray code.
#pragma once

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/slab.h"
#include "lumigraph/render/slab_rule.h"

#include <cstdint>

namespace lumigraph::detail {

/// pack_rgba(rounded_rgba8(shade_with_depth(slab, basis, hits[n]), {})) for n < count, bit for bit. A ray whose four
/// nodes around find one surface (the case of depth_proxy that needs no vote: most rays) is computed in
/// double-precision SIMD lanes with the per-ray code's operations in its order; any other ray by shade_with_depth
/// itself. Returns how many rays the lanes computed.
int shade_hits_with_depth(const Slab& slab, Basis basis, const SlabHit* hits, int count, std::uint32_t* out);

/// Name of the SIMD target shade_hits_with_depth dispatches to on this CPU.
const char* depth_simd_target();

} // namespace lumigraph::detail
