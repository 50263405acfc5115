// SPDX-License-Identifier: MIT
// Rigid transforms between spaces (rotation + translation), named a_from_b.
#pragma once

#include "lumigraph/core/vec.h"

#include <array>

namespace lumigraph {

/// A rigid transform p' = R p + t. Rotation rows are orthonormal (checked where files are read).
struct RigidTransform {
    std::array<Vec3, 3> rotation_rows{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    Vec3 translation{};

    static RigidTransform identity() { return {}; }
    /// Maps the canonical axes onto x_axis, y_axis, z_axis (orthonormal, right-handed) and the origin onto origin.
    static RigidTransform from_axes(const Vec3& x_axis, const Vec3& y_axis, const Vec3& z_axis, const Vec3& origin);

    Vec3 apply_point(const Vec3& p) const { return apply_vector(p) + translation; }
    Vec3 apply_vector(const Vec3& v) const {
        return {dot(rotation_rows[0], v), dot(rotation_rows[1], v), dot(rotation_rows[2], v)};
    }
    RigidTransform inverse() const;
    /// The 3x4 matrix [R | t], row major.
    std::array<double, 12> to_matrix() const;
    static RigidTransform from_matrix(const std::array<double, 12>& m);
    /// Largest deviation of R from an orthonormal, right-handed rotation (0 for an exact one).
    double rotation_error() const;
    bool is_finite() const;
};

} // namespace lumigraph
