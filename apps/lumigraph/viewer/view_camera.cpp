// SPDX-License-Identifier: MIT
#include "viewer/view_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lumigraph::viewer {
namespace {

constexpr double pi = std::numbers::pi;

/// `v` turned by `angle` radians about the unit axis `axis` (Rodrigues).
Vec3 rotated(const Vec3& v, const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return c * v + s * cross(axis, v) + (1 - c) * dot(axis, v) * axis;
}

} // namespace

ViewCamera ViewCamera::default_for(const LightField& light_field, double fov_deg) {
    const SlabGeometry& g = light_field.slab(0).geometry();
    const double hu = 0.5 * std::max(g.uv.width(), g.uv.height());
    const double z = std::max(hu / std::tan(fov_deg * pi / 360.0), 1.05 * g.st_z);
    const Vec3 eye{0.5 * (g.st.x0 + g.st.x1), 0.5 * (g.st.y0 + g.st.y1), z};
    const Vec3 target{0.5 * (g.uv.x0 + g.uv.x1), 0.5 * (g.uv.y0 + g.uv.y1), 0};
    ViewCamera v;
    v.eye = g.world_from_slab.apply_point(eye);
    v.look_at = g.world_from_slab.apply_point(target);
    v.up = g.world_from_slab.apply_vector({0, 1, 0});
    v.fov_deg = fov_deg;
    return v;
}

Camera ViewCamera::camera(int width, int height) const {
    Camera c = Camera::look_at(eye, look_at, up, fov_deg, width, height);
    c.focal_plane_z = focal_plane_z;
    c.aperture = aperture;
    return c;
}

void ViewCamera::orbit(double dx, double dy, int height) {
    const double per_pixel = pi / std::max(height, 1);
    const Vec3 axis_up = normalize(up);
    Vec3 offset = eye - look_at;
    offset = rotated(offset, axis_up, -dx * per_pixel);
    const Vec3 right = normalize(cross(-offset, axis_up));
    // Pitch, limited so that the view direction never reaches the up axis.
    const double elevation = std::asin(std::clamp(dot(normalize(offset), axis_up), -1.0, 1.0));
    const double limit = pi / 2 - pi / 180;
    const double pitch = std::clamp(elevation + dy * per_pixel, -limit, limit) - elevation;
    offset = rotated(offset, right, -pitch);
    eye = look_at + offset;
}

void ViewCamera::pan(double dx, double dy, int height) {
    const Vec3 forward = normalize(look_at - eye);
    const Vec3 right = normalize(cross(forward, up));
    const Vec3 true_up = cross(right, forward);
    // One pixel on the look-at plane: the film plane of Camera::look_at lies there.
    const double pixel = 2 * distance() * std::tan(fov_deg * pi / 360.0) / std::max(height, 1);
    const Vec3 shift = (-dx * pixel) * right + (dy * pixel) * true_up;
    eye += shift;
    look_at += shift;
}

void ViewCamera::dolly(double steps) {
    const Vec3 offset = eye - look_at;
    const double d = length(offset);
    const double wanted = std::max(d * std::pow(0.9, steps), 1e-6 * std::max(d, 1.0));
    eye = look_at + offset * (wanted / d);
}

void ViewCamera::fly(double forward, double right, double upward, double seconds) {
    const Vec3 f = normalize(look_at - eye);
    const Vec3 r = normalize(cross(f, up));
    const Vec3 u = cross(r, f);
    const double step = 0.5 * distance() * seconds;
    const Vec3 shift = (forward * step) * f + (right * step) * r + (upward * step) * u;
    eye += shift;
    look_at += shift;
}

double lens_focal_step(double focal_plane_z, double st_z, int direction) {
    const double z = std::clamp(focal_plane_z + direction * st_z / 20, -2 * st_z, 0.9 * st_z);
    return std::abs(z) < st_z * 1e-6 ? 0.0 : z;
}

double lens_aperture_step(double aperture, int direction) {
    if (direction > 0) return aperture < 1 ? 1.0 : std::min(aperture + 0.5, 8.0);
    return aperture - 0.5 < 1 ? 0.0 : aperture - 0.5;
}

double lens_aperture_of_slider(double value) {
    return value >= 1 ? value : value < 0.5 ? 0.0 : 1.0;
}

bool same_camera(const Camera& a, const Camera& b) {
    return a.eye == b.eye && a.film_origin == b.film_origin && a.film_x == b.film_x && a.film_y == b.film_y &&
           a.width == b.width && a.height == b.height && a.focal_plane_z == b.focal_plane_z && a.aperture == b.aperture;
}

} // namespace lumigraph::viewer
