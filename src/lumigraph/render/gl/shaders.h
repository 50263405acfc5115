// SPDX-License-Identifier: MIT
// GLSL sources of the `gl` method (GLSL 4.50 core).
#pragma once

namespace lumigraph::detail {

/// Most slabs the fragment shader's slab rule handles (the light field's limit).
inline constexpr int gl_max_slabs = 6;

/// Passes clip-space positions and the piece's flat integers (slab, node, tile) through.
extern const char* const gl_piece_vertex_shader;
/// Per fragment: the pixel's ray exactly as rt computes it, the slab rule over every slab, the node's basis weight
/// (the st_weights rule with border clamping), the tile-ownership test, four texelFetch()es with rt's bilinear
/// weights, and the contribution quantised to 2^-12 so that additive blending is exact in any order.
extern const char* const gl_piece_fragment_shader;

} // namespace lumigraph::detail
