// SPDX-License-Identifier: MIT
// Pinhole camera construction and validation.
#include "lumigraph/core/camera.h"

#include "lumigraph/core/error.h"

#include <cmath>
#include <numbers>

namespace lumigraph {

Camera Camera::look_at(const Vec3& eye, const Vec3& target, const Vec3& up, double fov_deg, int width, int height) {
    if (!is_finite(eye) || !is_finite(target) || !is_finite(up)) fail("camera: eye, look_at and up must be finite");
    if (!(fov_deg > 0.0 && fov_deg < 180.0)) fail("camera: fov_deg {} is outside (0, 180)", fov_deg);
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side)
        fail("camera: size {}x{} is outside 1..{}", width, height, max_image_side);
    const Vec3 to_target = target - eye;
    const double distance = length(to_target);
    if (!(distance > 0)) fail("camera: eye and look_at coincide");
    const Vec3 forward = to_target / distance;
    const Vec3 side = cross(forward, up);
    if (!(length(side) > 1e-9 * length(up))) fail("camera: up is zero or parallel to the viewing direction");
    const Vec3 right = normalize(side);
    const Vec3 true_up = cross(right, forward);
    const double half_h = distance * std::tan(fov_deg * std::numbers::pi / 360.0);
    const double half_w = half_h * width / height;
    Camera c;
    c.eye = eye;
    c.width = width;
    c.height = height;
    c.film_x = right * (2.0 * half_w / width);
    c.film_y = true_up * (2.0 * half_h / height);
    c.film_origin = target - right * half_w - true_up * half_h;
    return c;
}

Camera Camera::transformed(const RigidTransform& b_from_a) const {
    Camera c = *this;
    c.eye = b_from_a.apply_point(eye);
    c.film_origin = b_from_a.apply_point(film_origin);
    c.film_x = b_from_a.apply_vector(film_x);
    c.film_y = b_from_a.apply_vector(film_y);
    return c;
}

void Camera::validate(const char* source) const {
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side)
        fail("{}: camera size {}x{} is outside 1..{}", source, width, height, max_image_side);
    if (!is_finite(eye) || !is_finite(film_origin) || !is_finite(film_x) || !is_finite(film_y))
        fail("{}: camera vectors must be finite", source);
    const Vec3 normal = cross(film_x, film_y);
    if (!(length(normal) > 1e-12 * length(film_x) * length(film_y)) || length(film_x) == 0 || length(film_y) == 0)
        fail("{}: camera film_x and film_y must be non-zero and not parallel", source);
    if (std::abs(dot(normal, film_origin - eye)) <= 1e-12 * length(normal) * length(film_origin - eye))
        fail("{}: camera eye lies on its film plane", source);
    if (!std::isfinite(focal_plane_z)) fail("{}: camera focal_plane_z must be finite", source);
    if (!(aperture == 0 || (aperture >= 1 && aperture <= max_aperture)))
        fail("{}: camera aperture = {} must be 0 (the basis as it is) or in [1, {}] ST node spacings", source, aperture,
             max_aperture);
}

Camera benchmark_camera(int width, int height) {
    const double z = 1.0 / std::tan(18.0 * std::numbers::pi / 180.0);
    return Camera::look_at({0, 0, z}, {0, 0, 0}, {0, 1, 0}, 36.0, width, height);
}

} // namespace lumigraph
