// SPDX-License-Identifier: MIT
// Pinhole camera in the paper's film-plane form (eye E, lower-left film corner F, pixel steps X and Y), world space.
#pragma once

#include "lumigraph/core/transform.h"
#include "lumigraph/core/vec.h"

namespace lumigraph {

/// A pinhole camera. Pixel (x, y), y up, has its centre at F + (x+0.5) X + (y+0.5) Y; the ray through it is
/// R = that point - E (paper 4.1). Any F, X, Y (off-axis, sheared) are allowed.
struct Camera {
    Vec3 eye;
    Vec3 film_origin; ///< F: lower-left corner of the film plane
    Vec3 film_x;      ///< X: one pixel's step along the film's x axis
    Vec3 film_y;      ///< Y: one pixel's step along the film's y axis (up)
    int width = 0;
    int height = 0;
    /// The synthetic lens (Isaksen et al. 2000): each slab's nodes look up the UV plane through the point where the
    /// ray meets the plane z = focal_plane_z of that slab's space (0: the UV plane, the plain two-plane lookup), and
    /// the ST basis is widened `aperture` times (in ST node spacings; 0: the basis as it is, else 1..max_aperture).
    /// Both are slab-space and travel unchanged through transformed(). render/focal_surface.h has the formula.
    double focal_plane_z = 0;
    double aperture = 0;

    /// A look-at camera; vertical field of view in degrees. The film plane is placed at the look-at distance, so the
    /// paper's benchmark view has its film plane on the UV plane.
    static Camera look_at(const Vec3& eye, const Vec3& target, const Vec3& up, double fov_deg, int width, int height);

    /// Direction (unnormalised) of the ray through film position (px, py) in pixels; pixel centres are at +0.5.
    Vec3 ray_direction(double px, double py) const { return film_origin + px * film_x + py * film_y - eye; }
    /// Whether the lens changes anything: a focal plane off the UV plane or an aperture.
    bool has_lens() const { return focal_plane_z != 0 || aperture != 0; }
    /// The same camera expressed in another space.
    Camera transformed(const RigidTransform& b_from_a) const;
    /// Throws lumigraph::Error naming `source` if the camera is degenerate (sizes, non-finite, parallel axes).
    void validate(const char* source) const;
};

/// Widest aperture a camera may have (ST node spacings).
inline constexpr double max_aperture = 16;

/// Largest image side any camera may have.
inline constexpr int max_image_side = 32768;
/// Narrowest field of view (degrees) a camera may have: narrower ones give film steps that underflow.
inline constexpr double min_fov_deg = 1e-3;

/// The paper's benchmark view (Table 1): eye on the axis at z = 1/tan(18 deg), looking down -z, 36 deg field of view.
Camera benchmark_camera(int width, int height);

} // namespace lumigraph
