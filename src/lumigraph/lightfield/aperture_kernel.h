// SPDX-License-Identifier: MIT
// The ST kernel of an aperture: a basis widened over more nodes, still a partition of unity (Isaksen et al. 2000).
#pragma once

#include "lumigraph/lightfield/basis.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lumigraph {

/// The widened basis, one formula in every method (the SIMD kernels and GLSL repeat these few lines):
///     K(sigma, tau; i, k) = P((sigma - i) / A, (tau - k) / A)  over every lattice node (i, k), inside the grid or not,
/// each node outside the grid folded onto its clamped edge node (as basis.h clamps), divided by the sum of P over the
/// same nodes, so the weights are non-negative and sum to exactly one at every point, the border included. P is the
/// basis's own profile (`basis_profile`), A = max(aperture, 1): aperture 1 is the basis itself (up to rounding).
/// Bilinear: a tent of radius A; cubic: the B-spline of radius 2A; constant: a box A wide (A nodes for whole A);
/// linear: the Courant hat of the diagonal split, A times larger.

/// P at node offset (x, y) = (sigma - i, tau - k) of the unwidened basis; separable ones are products of
/// basis_profile_1d.
inline double basis_profile_1d(Basis basis, double x) {
    const double a = std::abs(x);
    switch (basis) {
    case Basis::constant:
        return x >= -0.5 && x < 0.5 ? 1.0 : 0.0; // the nearest node, halves round up
    case Basis::cubic:
        if (a < 1) return (4 - 6 * a * a + 3 * a * a * a) / 6;
        return a < 2 ? (2 - a) * (2 - a) * (2 - a) / 6 : 0.0;
    default:
        return std::max(0.0, 1 - a);
    }
}

inline double basis_profile(Basis basis, double x, double y) {
    if (basis != Basis::linear) return basis_profile_1d(basis, x) * basis_profile_1d(basis, y);
    // The hat of the split from (i, k) to (i + 1, k + 1): one minus the larger offset on the diagonal's quadrants.
    const double w = x * y >= 0 ? 1 - std::max(std::abs(x), std::abs(y)) : 1 - std::abs(x) - std::abs(y);
    return std::max(0.0, w);
}

/// Half the width of the basis's support in node spacings (unwidened).
inline double basis_radius(Basis basis) {
    return basis == Basis::constant ? 0.5 : basis == Basis::cubic ? 2.0 : 1.0;
}

/// A = max(aperture, 1): the widening factor of camera.h's aperture.
inline double aperture_scale(double aperture) {
    return std::max(aperture, 1.0);
}

/// The weights of K at (sigma, tau) in [0, ns-1] x [0, nt-1] with widening `scale` (aperture_scale), summed per grid
/// node, in double (the reference reconstruction uses it). Replaces `out`.
void aperture_st_weights(Basis basis, double scale, double sigma, double tau, int ns, int nt,
                         std::vector<NodeWeight>& out);

} // namespace lumigraph
