// SPDX-License-Identifier: MIT
#include "views.h"

namespace lumigraph::test {

Camera on_axis_view(Size s) {
    return benchmark_camera(s.width, s.height);
}

Camera off_axis_view(Size s) {
    return Camera::look_at({0.4, -0.3, 2.6}, {0.1, 0.05, 0}, {0, 1, 0}, 40, s.width, s.height);
}

Camera rolled_view(Size s) {
    return Camera::look_at({-0.2, 0.3, 3.0}, {0, 0, 0}, {0.5, 1, 0}, 30, s.width, s.height);
}

Camera wide_view(Size s) {
    return Camera::look_at({0.0, 0.0, 3.5}, {0, 0, 0}, {0, 1, 0}, 60, s.width, s.height);
}

Camera oblique_view(Size s) {
    return Camera::look_at({1.6, 0.2, 2.2}, {0.0, 0.0, 0}, {0, 1, 0}, 45, s.width, s.height);
}

Camera film_plane_view(const SlabGeometry& g, Vec3 eye, Size s) {
    Camera c;
    c.eye = eye;
    c.film_origin = {g.uv.x0, g.uv.y0, 0};
    c.film_x = {g.uv.width() / s.width, 0, 0};
    c.film_y = {0, g.uv.height() / s.height, 0};
    c.width = s.width;
    c.height = s.height;
    return c.transformed(g.world_from_slab);
}

std::vector<Camera> standard_views(Size on_axis, Size off_axis, Size rolled, Size wide, Size oblique) {
    return {on_axis_view(on_axis), off_axis_view(off_axis), rolled_view(rolled), wide_view(wide),
            oblique_view(oblique)};
}

std::vector<Camera> box_views(Size s) {
    return {
        Camera::look_at({0.5, 0.3, 4.0}, {0, 0, -0.1}, {0, 1, 0}, 40, s.width, s.height),
        Camera::look_at({4.0, 0.3, 4.0}, {0, 0, -0.1}, {0, 0, 1}, 50, s.width, s.height), // between +z and +x
        Camera::look_at({-3.6, -3.6, -3.6}, {0, 0, -0.1}, {0, 0, 1}, 50, s.height,
                        s.height), // a corner: three faces
    };
}

std::vector<NamedView> eye_anywhere_views() {
    const Size s{48, 40};
    return {
        {"between_the_planes", Camera::look_at({0.1, 0.05, 0.8}, {0, 0, 0}, {0, 1, 0}, 60, s.width, s.height)},
        {"near_the_uv_plane", Camera::look_at({-0.2, 0.3, 0.35}, {0.1, 0, 0}, {0, 1, 0}, 70, s.width, s.height)},
        {"on_the_st_plane", Camera::look_at({0.1, 0.05, 1.0}, {0, 0, 0}, {0, 1, 0}, 60, s.width, s.height)},
        {"beyond_the_st_plane", Camera::look_at({0.1, 0.05, 1.4}, {0, 0, 0}, {0, 1, 0}, 60, s.width, s.height)},
        {"looking_sideways", Camera::look_at({0.0, 0.0, 0.6}, {1, 0.2, 0.3}, {0, 0, 1}, 50, s.width, s.height)},
    };
}

std::vector<NamedView> inside_box_views() {
    const Size s{40, 40};
    return {
        {"inside_box_front", Camera::look_at({0.2, 0.1, 1.6}, {0, 0, -0.1}, {0, 1, 0}, 60, s.width, s.height)},
        {"inside_box_corner", Camera::look_at({1.3, 1.2, 1.4}, {0, 0, -0.1}, {0, 0, 1}, 60, s.width, s.height)},
    };
}

} // namespace lumigraph::test
