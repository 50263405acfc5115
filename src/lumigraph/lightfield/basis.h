// SPDX-License-Identifier: MIT
// ST basis functions (constant, linear, bilinear, cubic B-spline): each non-negative and a partition of unity.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace lumigraph {

enum class Basis { constant, linear, bilinear, cubic };

/// Every basis, in the enum's order (the GLSL code and the CLI list them in this order too).
inline constexpr std::array<Basis, 4> all_bases{Basis::constant, Basis::linear, Basis::bilinear, Basis::cubic};

std::optional<Basis> parse_basis(std::string_view name);
const char* basis_name(Basis basis);
/// "constant, linear, bilinear, cubic".
std::string basis_names();

/// Most nodes any basis weights at one point (cubic: 4x4).
inline constexpr int max_basis_nodes = 16;

struct NodeWeight {
    int i = 0, k = 0; ///< node indices along s and t, already clamped to the grid
    float weight = 0;
};

/// Weights of the ST nodes at continuous node index (sigma, tau) in [0, ns-1] x [0, nt-1], ns, nt >= 2.
/// Writes at most max_basis_nodes entries and returns how many; they sum to one. Node indices outside the grid
/// clamp to the nearest edge node (edge replicated), the same in every method.
/// constant: nearest node (halves round up). linear: each cell split along the diagonal from (i,k) to (i+1,k+1),
/// barycentric weights. bilinear: tensor hat. cubic: uniform cubic B-spline tensor over 4x4 nodes.
int st_weights(Basis basis, float sigma, float tau, int ns, int nt, NodeWeight* out);

/// Uniform cubic B-spline weights of nodes floor-1 .. floor+2 at fraction f in [0, 1].
inline void cubic_bspline_weights(float f, float w[4]) {
    const float f2 = f * f, f3 = f2 * f;
    const float g = 1.0f - f;
    w[0] = g * g * g / 6.0f;
    w[1] = (3.0f * f3 - 6.0f * f2 + 4.0f) / 6.0f;
    w[2] = (-3.0f * f3 + 3.0f * f2 + 3.0f * f + 1.0f) / 6.0f;
    w[3] = f3 / 6.0f;
}

} // namespace lumigraph
