// SPDX-License-Identifier: MIT
// Primitive intersection, shading and the named procedural scenes.
#include "lumigraph/synth/scene.h"

#include "lumigraph/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lumigraph {
namespace {

constexpr double pi = std::numbers::pi;

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

Vec3 mix(const Vec3& a, const Vec3& b, double w) {
    return a + w * (b - a);
}

std::uint8_t quantise(double c) {
    return std::uint8_t(std::clamp(c, 0.0, 1.0) * 255.0 + 0.5);
}

// Smallest root of a t^2 + 2 b t + c = 0 above t_min, if any (unit-sphere style quadratic).
bool nearest_root(double a, double b, double c, double t_min, double t_max, double& t) {
    const double disc = b * b - a * c;
    if (disc < 0 || a <= 0) return false;
    const double root = std::sqrt(disc);
    t = (-b - root) / a;
    if (t <= t_min) t = (-b + root) / a;
    return t > t_min && t < t_max;
}

Texture checker(const Vec3& a, const Vec3& b, const Vec3& cells) {
    Texture t;
    t.kind = Texture::Kind::checker;
    t.colour_a = a;
    t.colour_b = b;
    t.cells = cells;
    return t;
}

Texture waves(const Vec3& base, const Vec3& amplitude, const Vec3& frequency, const Vec3& phase = {}) {
    Texture t;
    t.kind = Texture::Kind::waves;
    t.colour_a = base;
    t.colour_b = amplitude;
    t.frequency = frequency;
    t.phase = phase;
    return t;
}

// A unit vector in the xy plane at `deg` degrees from +x, tilted up by `tilt_deg`.
Vec3 heading(double deg, double tilt_deg) {
    const double a = deg * pi / 180, e = tilt_deg * pi / 180;
    return {std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e)};
}

void add_long_ellipsoid(Scene& scene, const Vec3& centre, const Vec3& radii, const Vec3& long_axis,
                        const Texture& texture) {
    // Any unit vector orthogonal to the long axis serves as the second axis.
    const Vec3 helper = std::abs(long_axis.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    const Vec3 y_axis = normalize(cross(helper, long_axis));
    scene.add_ellipsoid(centre, radii, long_axis, y_axis, texture);
}

std::unique_ptr<Scene> fruit_scene() {
    auto scene = std::make_unique<Scene>();
    // The bowl sits around the UV plane (z = 0), from the table top at z = -0.28 to the pear's tip at z = 0.16: the
    // nearer a surface lies to the UV plane, the less the ST grid ghosts it (the disparity between neighbouring
    // nodes is ds * |z| / (d - z): at most 2 UV samples for 32x32 nodes and 256x256 samples).
    scene->add_box({-1, -1, -0.38}, {1, 1, -0.28}, checker({0.92, 0.86, 0.70}, {0.55, 0.14, 0.12}, {0.4, 0.4, 0}));
    scene->add_ellipsoid({0, 0, -0.26}, {0.8, 0.8, 0.06}, {1, 0, 0}, {0, 1, 0},
                         waves({0.25, 0.45, 0.75}, {0.08, 0.10, 0.12}, {1.5, 1.5, 4}));
    // Orange, apple, lemon, a bunch of grapes, a banana and an upright pear (squat: a bowl seen from above).
    scene->add_ellipsoid({-0.32, -0.22, -0.12}, {0.22, 0.22, 0.12}, {1, 0, 0}, {0, 1, 0},
                         waves({0.95, 0.55, 0.12}, {0.05, 0.04, 0.02}, {6, 6, 6}));
    scene->add_ellipsoid({0.36, -0.22, -0.13}, {0.21, 0.21, 0.11}, {1, 0, 0}, {0, 1, 0},
                         waves({0.78, 0.16, 0.12}, {0.15, 0.18, 0.04}, {0.5, 3, 0.7}));
    add_long_ellipsoid(*scene, {0.02, 0.42, -0.15}, {0.28, 0.17, 0.1}, heading(20, 0),
                       waves({0.95, 0.85, 0.25}, {0.04, 0.05, 0.03}, {5, 5, 5}));
    const Vec3 grape_centres[] = {{-0.5, 0.3, -0.2},    {-0.62, 0.18, -0.21}, {-0.42, 0.16, -0.2},
                                  {-0.56, 0.42, -0.21}, {-0.5, 0.26, -0.1},   {-0.4, 0.34, -0.12}};
    for (const Vec3& c : grape_centres)
        scene->add_sphere(c, 0.08, waves({0.42, 0.18, 0.45}, {0.08, 0.04, 0.08}, {3, 3, 3}));
    add_long_ellipsoid(*scene, {0.45, 0.3, -0.1}, {0.45, 0.1, 0.08}, heading(-60, 6),
                       waves({0.93, 0.80, 0.22}, {0.06, 0.08, 0.06}, {2, 2, 2}));
    add_long_ellipsoid(*scene, {0.0, -0.02, -0.04}, {0.2, 0.17, 0.17}, {0, 0, 1},
                       waves({0.55, 0.72, 0.22}, {0.10, 0.08, 0.05}, {2, 2, 1.5}));
    return scene;
}

std::unique_ptr<Scene> plane_scene() {
    auto scene = std::make_unique<Scene>();
    // cos(pi x) and cos(2 pi y) have zero slope at x, y = +-1, so the UV extent's clamped edge samples stay exact.
    scene->add_rectangle(-1.6, 1.6, -1.6, 1.6, 0.0, waves({0.55, 0.45, 0.5}, {0.3, -0.25, 0.2}, {0.5, 1, 0}));
    return scene;
}

std::unique_ptr<Scene> depth_scene() {
    auto scene = std::make_unique<Scene>();
    scene->add_rectangle(-1, 1, -1, 1, -1, checker({0.85, 0.85, 0.8}, {0.15, 0.25, 0.45}, {0.2, 0.2, 0}));
    scene->add_sphere({-0.5, -0.5, -0.65}, 0.3, checker({0.9, 0.3, 0.2}, {0.95, 0.9, 0.8}, {0.15, 0.15, 0.15}));
    scene->add_box({0.2, -0.8, -0.6}, {0.8, -0.2, -0.25},
                   checker({0.2, 0.7, 0.3}, {0.9, 0.9, 0.4}, {0.12, 0.12, 0.12}));
    scene->add_sphere({0.45, 0.45, -0.05}, 0.25, checker({0.3, 0.3, 0.9}, {0.9, 0.9, 0.95}, {0.1, 0.1, 0.1}));
    add_long_ellipsoid(*scene, {-0.45, 0.4, 0.3}, {0.32, 0.15, 0.15}, heading(35, 0),
                       checker({0.95, 0.6, 0.1}, {0.3, 0.1, 0.05}, {0.08, 0.08, 0.08}));
    scene->add_sphere({0.0, 0.0, 0.6}, 0.2, checker({0.85, 0.2, 0.6}, {0.95, 0.95, 0.95}, {0.07, 0.07, 0.07}));
    return scene;
}

} // namespace

Vec3 Texture::albedo(const Vec3& p) const {
    Vec3 c;
    if (kind == Kind::checker) {
        double s = 1;
        for (int axis = 0; axis < 3; ++axis)
            if (cells[axis] > 0) s *= std::sin(pi * p[axis] / cells[axis]);
        c = mix(colour_a, colour_b, smoothstep(-softness, softness, s));
    } else {
        const double g =
            (std::cos(2 * pi * frequency.x * p.x + phase.x) + std::cos(2 * pi * frequency.y * p.y + phase.y) +
             std::cos(2 * pi * frequency.z * p.z + phase.z)) /
            3;
        c = colour_a + g * colour_b;
    }
    return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

bool Primitive::intersect(const Vec3& origin, const Vec3& direction, double t_min, double t_max, Hit& hit) const {
    switch (shape) {
    case Shape::sphere: {
        const Vec3 oc = origin - centre;
        double t;
        if (!nearest_root(dot(direction, direction), dot(oc, direction), dot(oc, oc) - radii.x * radii.x, t_min, t_max,
                          t))
            return false;
        hit.t = t;
        hit.normal = (oc + t * direction) / radii.x;
        return true;
    }
    case Shape::ellipsoid: {
        // In the unit-sphere space of the ellipsoid: rotate into its axes, divide by the semi-axes.
        const Vec3 lo_ = axes.apply_vector(origin - centre), ld_ = axes.apply_vector(direction);
        const Vec3 o{lo_.x / radii.x, lo_.y / radii.y, lo_.z / radii.z};
        const Vec3 d{ld_.x / radii.x, ld_.y / radii.y, ld_.z / radii.z};
        double t;
        if (!nearest_root(dot(d, d), dot(o, d), dot(o, o) - 1, t_min, t_max, t)) return false;
        const Vec3 q = o + t * d;
        const Vec3 g{q.x / radii.x, q.y / radii.y, q.z / radii.z}; // gradient in the ellipsoid's axes
        hit.t = t;
        hit.normal = normalize(g.x * axes.rotation_rows[0] + g.y * axes.rotation_rows[1] + g.z * axes.rotation_rows[2]);
        return true;
    }
    case Shape::box: {
        double t0 = t_min, t1 = t_max;
        int axis_in = -1;
        for (int a = 0; a < 3; ++a) {
            const double o = origin[a], d = direction[a];
            if (d == 0) {
                if (o < lo[a] || o > hi[a]) return false;
                continue;
            }
            double ta = (lo[a] - o) / d, tb = (hi[a] - o) / d;
            if (ta > tb) std::swap(ta, tb);
            if (ta > t0) {
                t0 = ta;
                axis_in = a;
            }
            t1 = std::min(t1, tb);
            if (t0 > t1) return false;
        }
        if (axis_in < 0) return false; // origin inside the box: not a scene we build
        hit.t = t0;
        hit.normal = {axis_in == 0 ? 1.0 : 0.0, axis_in == 1 ? 1.0 : 0.0, axis_in == 2 ? 1.0 : 0.0};
        return true;
    }
    case Shape::rectangle: {
        if (direction.z == 0) return false;
        const double t = (lo.z - origin.z) / direction.z;
        if (!(t > t_min && t < t_max)) return false;
        const double x = origin.x + t * direction.x, y = origin.y + t * direction.y;
        if (x < lo.x || x > hi.x || y < lo.y || y > hi.y) return false;
        hit.t = t;
        hit.normal = {0, 0, 1};
        return true;
    }
    }
    return false;
}

void Scene::add_sphere(const Vec3& centre, double radius, const Texture& texture) {
    Primitive p;
    p.shape = Primitive::Shape::sphere;
    p.centre = centre;
    p.radii = {radius, radius, radius};
    p.texture = texture;
    m_primitives.push_back(p);
}

void Scene::add_ellipsoid(const Vec3& centre, const Vec3& radii, const Vec3& x_axis, const Vec3& y_axis,
                          const Texture& texture) {
    if (std::abs(length(x_axis) - 1) > 1e-9 || std::abs(length(y_axis) - 1) > 1e-9 ||
        std::abs(dot(x_axis, y_axis)) > 1e-9)
        fail("ellipsoid axes ({}, {}, {}) and ({}, {}, {}) are not orthonormal", x_axis.x, x_axis.y, x_axis.z, y_axis.x,
             y_axis.y, y_axis.z);
    if (!(radii.x > 0 && radii.y > 0 && radii.z > 0)) fail("ellipsoid radii must be > 0");
    Primitive p;
    p.shape = Primitive::Shape::ellipsoid;
    p.centre = centre;
    p.radii = radii;
    // Rows are the ellipsoid's axes, so apply_vector maps world directions into its frame.
    p.axes.rotation_rows = {x_axis, y_axis, cross(x_axis, y_axis)};
    p.texture = texture;
    m_primitives.push_back(p);
}

void Scene::add_box(const Vec3& lo, const Vec3& hi, const Texture& texture) {
    Primitive p;
    p.shape = Primitive::Shape::box;
    p.lo = lo;
    p.hi = hi;
    p.texture = texture;
    m_primitives.push_back(p);
}

void Scene::add_rectangle(double x0, double x1, double y0, double y1, double z, const Texture& texture) {
    Primitive p;
    p.shape = Primitive::Shape::rectangle;
    p.lo = {x0, y0, z};
    p.hi = {x1, y1, z};
    p.texture = texture;
    m_primitives.push_back(p);
}

void Scene::set_light(const Vec3& towards_light, double ambient, double diffuse) {
    m_towards_light = normalize(towards_light);
    m_ambient = ambient;
    m_diffuse = diffuse;
}

Vec3 Scene::shade(std::size_t index, const Vec3& p, const Vec3& n) const {
    const double lambert = std::max(0.0, dot(n, m_towards_light));
    return (m_ambient + m_diffuse * lambert) * m_primitives[index].texture.albedo(p);
}

Rgba8 Scene::trace(const Vec3& origin, const Vec3& direction) const {
    double hit_t = 0;
    return trace(origin, direction, hit_t);
}

Rgba8 Scene::trace(const Vec3& origin, const Vec3& direction, double& hit_t) const {
    double t_max = std::numeric_limits<double>::infinity();
    hit_t = t_max;
    std::size_t nearest = m_primitives.size();
    Hit hit, best;
    for (std::size_t i = 0; i < m_primitives.size(); ++i)
        if (m_primitives[i].intersect(origin, direction, 0.0, t_max, hit)) {
            t_max = hit.t;
            best = hit;
            nearest = i;
        }
    if (nearest == m_primitives.size()) return {0, 0, 0, 0};
    hit_t = best.t;
    const Vec3 n = dot(best.normal, direction) > 0 ? -best.normal : best.normal;
    const Vec3 c = shade(nearest, origin + best.t * direction, n);
    return {quantise(c.x), quantise(c.y), quantise(c.z), 255};
}

std::vector<std::string> scene_names() {
    return {"fruit", "plane", "depth"};
}

std::unique_ptr<Scene> make_scene(std::string_view name) {
    if (name == "fruit") return fruit_scene();
    if (name == "plane") return plane_scene();
    if (name == "depth") return depth_scene();
    std::string valid;
    for (const std::string& n : scene_names()) valid += (valid.empty() ? "" : ", ") + n;
    fail("unknown scene '{}': expected one of {}", name, valid);
}

} // namespace lumigraph
