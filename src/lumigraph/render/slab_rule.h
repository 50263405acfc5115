// SPDX-License-Identifier: MIT
// Which slab covers a ray: the one rule every method follows.
#pragma once

#include "lumigraph/core/vec.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/lightfield/slab.h"

namespace lumigraph {

/// A slab covers the eye ray E + lambda R (slab space) when the eye lies on the viewing side of its UV plane (E.z > 0:
/// beyond the ST plane, on it or between the planes; the object's side is excluded), the ray heads towards the UV
/// plane (R.z < 0), the ray's line meets the ST plane on the node grid (sigma in [0, ns-1], tau in [0, nt-1]; behind
/// the eye when the eye is between the planes) and the UV plane inside the UV extent. Among the slabs that cover a ray,
/// the one whose planes face it most squarely wins: the largest -R.z / |R| (the same |R| in every slab: transforms are
/// rigid); ties go to the lower slab index. Pixels no slab covers get the background.
struct SlabHit {
    double sigma, tau; ///< continuous ST node indices
    double mu, nu;     ///< continuous UV sample indices
};

/// Whether slab `g` can cover any ray from `eye` (slab space): the eye lies on the viewing side of its UV plane.
inline bool eye_can_see_slab(const SlabGeometry&, const Vec3& eye) {
    return eye.z > 0;
}

/// Whether the eye lies beyond the ST plane of `g` (slab space): gl then draws its pieces on that plane, else on the UV
/// plane (tile_pieces.h).
inline bool eye_beyond_st(const SlabGeometry& g, const Vec3& eye) {
    return eye.z > g.st_z;
}

/// The intersection of the slab-space ray with slab `g`, or false if `g` does not cover it.
inline bool intersect_slab(const SlabGeometry& g, const Vec3& eye, const Vec3& ray, SlabHit& hit) {
    if (!eye_can_see_slab(g, eye) || !(ray.z < 0)) return false;
    const double lambda_st = (g.st_z - eye.z) / ray.z;
    const double lambda_uv = -eye.z / ray.z;
    hit.sigma = g.sigma_of(eye.x + lambda_st * ray.x);
    hit.tau = g.tau_of(eye.y + lambda_st * ray.y);
    hit.mu = g.mu_of(eye.x + lambda_uv * ray.x);
    hit.nu = g.nu_of(eye.y + lambda_uv * ray.y);
    return hit.sigma >= 0 && hit.sigma <= g.ns - 1 && hit.tau >= 0 && hit.tau <= g.nt - 1 && hit.mu >= -0.5 &&
           hit.mu <= g.nu - 0.5 && hit.nu >= -0.5 && hit.nu <= g.nv - 0.5;
}

/// The slab rule over every slab of `lf` for a world-space ray: the index of the slab that covers it and faces it most
/// squarely, ties to the lower index, with its intersection in `hit`; -1 if none covers it. (The SIMD kernels'
/// choose_slabs and the gl shader's loop apply the same rule per lane and per fragment.)
/// The same rule given the ray in each slab's space: `ray_in(s, eye, ray)` sets slab s's slab-space eye and ray.
template <class RayIn> int choose_slab_of(const LightField& lf, RayIn&& ray_in, SlabHit& hit) {
    int best = -1;
    double best_score = 0;
    for (int s = 0; s < lf.slab_count(); ++s) {
        Vec3 eye, ray;
        ray_in(s, eye, ray);
        SlabHit h;
        if (!intersect_slab(lf.slab(s).geometry(), eye, ray, h)) continue;
        if (best < 0 || -ray.z > best_score) {
            best = s;
            best_score = -ray.z;
            hit = h;
        }
    }
    return best;
}

inline int choose_slab(const LightField& lf, const Vec3& world_eye, const Vec3& world_ray, SlabHit& hit) {
    return choose_slab_of(
        lf,
        [&](int s, Vec3& eye, Vec3& ray) {
            const RigidTransform slab_from_world = lf.slab(s).geometry().world_from_slab.inverse();
            eye = slab_from_world.apply_point(world_eye);
            ray = slab_from_world.apply_vector(world_ray);
        },
        hit);
}

} // namespace lumigraph
