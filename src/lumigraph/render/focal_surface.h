// SPDX-License-Identifier: MIT
// The per-node UV lookup of a focal surface (Isaksen, McMillan, Gortler 2000), in slab space: the one formula rt, sw,
// gl (through uniforms) and the reference reconstruction use.
#pragma once

#include "lumigraph/core/vec.h"
#include "lumigraph/lightfield/slab.h"

#include <cmath>

namespace lumigraph {

/// A point of the UV plane (slab space, z = 0).
struct UvPoint {
    double x = 0, y = 0;
};

/// The point at height z (slab space) of the ray E + lambda R; R.z must not be 0.
inline Vec3 ray_point_at_z(const Vec3& eye, const Vec3& ray, double z) {
    if (z == eye.z) return eye;
    const double lambda = (z - eye.z) / ray.z;
    return {eye.x + lambda * ray.x, eye.y + lambda * ray.y, z};
}

/// Where the line from the ST node at `node_st` (slab space, on the ST plane z = node_st.z) through `point` (slab
/// space: the ray's point on the focal surface) crosses the UV plane. `point.z` must differ from node_st.z. A point on
/// the UV plane maps to itself exactly (the focal plane z = 0 is today's lookup, the same for every node). The depth
/// correction replaces the focal plane by a per-ray depth: `point` = ray_point_at_z(E, R, depth of the ray).
inline UvPoint uv_for_node(const Vec3& node_st, const Vec3& point) {
    if (point.z == 0) return {point.x, point.y};
    const double k = node_st.z / (node_st.z - point.z); // line parameter from the node (0) through point (1) to UV
    return {node_st.x + k * (point.x - node_st.x), node_st.y + k * (point.y - node_st.y)};
}

/// Whether the plane z = focal_z can serve as a focal plane of slab `g`: every line from a node through it must reach
/// the UV plane, so it must not be the ST plane itself (within 1e-6 of the slab's depth).
inline bool focal_plane_usable(const SlabGeometry& g, double focal_z) {
    return std::isfinite(focal_z) && std::abs(focal_z - g.st_z) > 1e-6 * g.st_z;
}

/// uv_for_node for the plane z = focal_z, in continuous UV sample indices, as the scan-converting methods use it: with
/// q = R.x/R.z and p = R.y/R.z of the slab-space ray from `slab_eye`, node (i, k) reads
///     mu = mu_a + mu_b q + mu_node i,   nu = nu_a + nu_b p + nu_node k
/// (affine in q and p for every node: the ray's point on the plane is, and uv_for_node is affine in it). With
/// focal_z = 0 this is the ray's own UV point for every node (mu_node = nu_node = 0).
struct FocalPlaneIndices {
    double mu_a = 0, mu_b = 0, mu_node = 0;
    double nu_a = 0, nu_b = 0, nu_node = 0;
};

/// The coefficients above, found by evaluating uv_for_node itself at three (ray, node) pairs per axis (it is affine
/// in both), so they are that formula and no other. `focal_plane_usable(g, focal_z)` must hold.
inline FocalPlaneIndices focal_plane_indices(const SlabGeometry& g, const Vec3& slab_eye, double focal_z) {
    // The ray with q = a, p = b meets the plane at E + (focal_z - E.z) (a, b, 1).
    auto at = [&](double q, double p) {
        const double h = focal_z - slab_eye.z;
        return Vec3{slab_eye.x + h * q, slab_eye.y + h * p, focal_z};
    };
    const Vec3 n00 = g.node_position(0, 0), n11 = g.node_position(1, 1);
    const UvPoint base = uv_for_node(n00, at(0, 0)), along = uv_for_node(n00, at(1, 1)),
                  next = uv_for_node(n11, at(0, 0));
    FocalPlaneIndices f;
    f.mu_a = g.mu_of(base.x);
    f.mu_b = g.mu_of(along.x) - f.mu_a;
    f.mu_node = g.mu_of(next.x) - f.mu_a;
    f.nu_a = g.nu_of(base.y);
    f.nu_b = g.nu_of(along.y) - f.nu_a;
    f.nu_node = g.nu_of(next.y) - f.nu_a;
    return f;
}

} // namespace lumigraph
