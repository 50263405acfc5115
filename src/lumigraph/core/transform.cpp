// SPDX-License-Identifier: MIT
// Rigid transforms between spaces.
#include "lumigraph/core/transform.h"

#include <algorithm>
#include <cmath>

namespace lumigraph {

RigidTransform RigidTransform::from_axes(const Vec3& x_axis, const Vec3& y_axis, const Vec3& z_axis,
                                         const Vec3& origin) {
    RigidTransform t;
    // Columns of R are the images of the canonical axes.
    t.rotation_rows = {Vec3{x_axis.x, y_axis.x, z_axis.x}, Vec3{x_axis.y, y_axis.y, z_axis.y},
                       Vec3{x_axis.z, y_axis.z, z_axis.z}};
    t.translation = origin;
    return t;
}

RigidTransform RigidTransform::inverse() const {
    RigidTransform inv;
    const auto& r = rotation_rows;
    inv.rotation_rows = {Vec3{r[0].x, r[1].x, r[2].x}, Vec3{r[0].y, r[1].y, r[2].y}, Vec3{r[0].z, r[1].z, r[2].z}};
    inv.translation = -inv.apply_vector(translation);
    return inv;
}

std::array<double, 12> RigidTransform::to_matrix() const {
    const auto& r = rotation_rows;
    return {r[0].x, r[0].y,        r[0].z, translation.x, r[1].x, r[1].y,
            r[1].z, translation.y, r[2].x, r[2].y,        r[2].z, translation.z};
}

RigidTransform RigidTransform::from_matrix(const std::array<double, 12>& m) {
    RigidTransform t;
    t.rotation_rows = {Vec3{m[0], m[1], m[2]}, Vec3{m[4], m[5], m[6]}, Vec3{m[8], m[9], m[10]}};
    t.translation = {m[3], m[7], m[11]};
    return t;
}

double RigidTransform::rotation_error() const {
    double err = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            err = std::max(err, std::abs(dot(rotation_rows[i], rotation_rows[j]) - (i == j ? 1.0 : 0.0)));
    const double det = dot(rotation_rows[0], cross(rotation_rows[1], rotation_rows[2]));
    return std::max(err, std::abs(det - 1.0));
}

bool RigidTransform::is_finite() const {
    return lumigraph::is_finite(rotation_rows[0]) && lumigraph::is_finite(rotation_rows[1]) &&
           lumigraph::is_finite(rotation_rows[2]) && lumigraph::is_finite(translation);
}

} // namespace lumigraph
