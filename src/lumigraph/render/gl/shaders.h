// SPDX-License-Identifier: MIT
// GLSL sources of the `gl` method (GLSL 4.50 core).
#pragma once

#include "lumigraph/lightfield/basis.h"

#include <string>

namespace lumigraph::detail {

/// Every contribution a pipe adds is a multiple of 1 / gl_partial_quanta (2^-12): exact in float in any order.
inline constexpr double gl_partial_quanta = 4096;
/// A depth map's miss (NaN) as the depth path's textures hold it, and the limit below which a depth is one.
inline constexpr float gl_miss_depth = -3.0e38f;
inline constexpr float gl_miss_limit = -1.0e38f;

/// Passes clip-space positions and the piece's flat integers (slab, node, tile) through, and the ray's indices and the
/// node's UV lookup at the vertex as perspective-correct varyings (read by the filtered fragment only).
extern const char* const gl_piece_vertex_shader;
/// Per fragment: the pixel's ray exactly as rt computes it, the slab rule over every slab, the node's basis weight
/// (the st_weights rule with border clamping), the tile-ownership test, four texelFetch()es with rt's bilinear
/// weights, and the contribution quantised to 2^-12 so that additive blending is exact in any order.
/// The constants it shares with the C++ side (max_slabs, the Basis values, the 2^-12 quantum) are written into its
/// prelude from their C++ definitions.
/// Each program is specialised (`v`) to its basis, to one slab or several and to the lens or none, so that llvmpipe,
/// which runs both sides of a branch on a uniform, runs only the code the frame needs.
/// `filtered` (GlOptions::texture_filter): the indices interpolated across the node's piece instead (they are affine in
/// its plane, the ST or the UV one), the slab rule recomputed only against other slabs, and the UV lookup filtered by
/// the texture unit. `weight_in_alpha` (filtered only, every sample opaque): one target, the weight written as its
/// alpha.
struct FragmentVariant {
    bool filtered = false, weight_in_alpha = false;
    Basis basis = Basis::bilinear;
    bool single_slab = false; ///< the light field has one slab (no slab rule loop)
    bool lens = false;        ///< the camera has a lens (SlabRaySetup::lens)
    /// The depth path (--depth stored): the film's slab, ray and depth from textures (render/cpu/depth_film.h), each
    /// node's term of surface_at on that surface and on a divided vote's front one, into four targets. Whole node
    /// images as tiles; no lens.
    bool depth = false;
};
std::string gl_piece_fragment_shader(const FragmentVariant& v);

} // namespace lumigraph::detail
