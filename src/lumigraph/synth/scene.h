// SPDX-License-Identifier: MIT
// Procedural scenes for synthetic light fields: analytic primitives with smooth solid textures, Lambert shading.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/core/transform.h"
#include "lumigraph/core/vec.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lumigraph {

/// A smooth solid texture: albedo (linear RGB in [0, 1]) as a function of the world-space hit point. Smooth means
/// band-limited: no hard edges, so a sampled light field can reconstruct it closely.
struct Texture {
    enum class Kind {
        checker, ///< colours a and b in a checkerboard of cell sizes `cells` (world units), blended by smoothstep
        waves,   ///< colour a plus colour b times a sum of three cosines of frequencies `frequency` (cycles per unit)
    };
    Kind kind = Kind::waves;
    Vec3 colour_a{0.5, 0.5, 0.5};
    Vec3 colour_b{0, 0, 0};
    Vec3 cells{0.25, 0.25, 0}; ///< checker: cell size along x, y, z in world units; 0 leaves that axis out
    double softness = 0.35;    ///< checker: blend width, as a fraction of the checker function's amplitude
    Vec3 frequency{1, 1, 1};   ///< waves: cycles per world unit along x, y, z
    Vec3 phase{0, 0, 0};       ///< waves: phase along x, y, z in radians

    /// Albedo at world-space point p.
    Vec3 albedo(const Vec3& p) const;
};

/// The nearest intersection of a ray with a primitive: parameter t along the (unnormalised) direction, unit normal.
struct Hit {
    double t = 0;
    Vec3 normal;
};

/// One analytic primitive in world space.
struct Primitive {
    enum class Shape {
        sphere,    ///< centre, radii.x
        ellipsoid, ///< centre, semi-axes radii along the rows of `axes` (orthonormal)
        box,       ///< axis-aligned box [lo, hi]
        rectangle, ///< axis-aligned rectangle lo.x..hi.x by lo.y..hi.y at z = lo.z (two-sided)
    };
    Shape shape = Shape::sphere;
    Vec3 centre, radii;
    RigidTransform axes;
    Vec3 lo, hi;
    Texture texture;

    /// Nearest hit with t in (t_min, t_max) of origin + t direction, if any.
    bool intersect(const Vec3& origin, const Vec3& direction, double t_min, double t_max, Hit& hit) const;
};

/// A list of primitives lit by one directional light plus ambient light; no shadows.
/// Colour = albedo * (ambient + diffuse * max(0, n.l)), with n turned to face the ray, quantised to 8 bits.
class Scene {
  public:
    void add_sphere(const Vec3& centre, double radius, const Texture& texture);
    /// Semi-axes `radii` (> 0) along unit, orthogonal `x_axis` and `y_axis` (and their cross product); throws
    /// lumigraph::Error otherwise.
    void add_ellipsoid(const Vec3& centre, const Vec3& radii, const Vec3& x_axis, const Vec3& y_axis,
                       const Texture& texture);
    void add_box(const Vec3& lo, const Vec3& hi, const Texture& texture);
    /// The rectangle [x0, x1] x [y0, y1] on the plane z.
    void add_rectangle(double x0, double x1, double y0, double y1, double z, const Texture& texture);
    /// Unit direction towards the light (world space) and the light's strengths.
    void set_light(const Vec3& towards_light, double ambient, double diffuse);

    /// Colour seen along the ray origin + t direction, t > 0 (world space, direction need not be unit): the shaded
    /// first hit with alpha 255, or (0, 0, 0, 0) if the ray misses everything.
    Rgba8 trace(const Vec3& origin, const Vec3& direction) const;
    /// As trace, and the hit's parameter t along `direction` in `hit_t` (infinity where the ray misses).
    Rgba8 trace(const Vec3& origin, const Vec3& direction, double& hit_t) const;
    /// Shaded linear colour (unclamped, unquantised) for a hit of primitive `index` at point p with normal n (unit,
    /// facing the viewer).
    Vec3 shade(std::size_t index, const Vec3& p, const Vec3& n) const;

    const std::vector<Primitive>& primitives() const { return m_primitives; }

  private:
    std::vector<Primitive> m_primitives;
    Vec3 m_towards_light = normalize(Vec3{0.35, 0.25, 0.9});
    double m_ambient = 0.35;
    double m_diffuse = 0.65;
};

/// The named scenes (world space; the default slab views them from z = 1 looking down -z):
/// - `fruit`: a bowl of fruit on a checkered table, within x, y in [-1, 1], z in [-1, 0.8] (the paper's test object);
/// - `plane`: one smoothly textured square on z = 0 covering [-1.6, 1.6]^2 and nothing else: the exactness oracle
///   for one slab (its UV plane), with texture gradients that vanish at x, y = +-1 (the UV extent's edges);
/// - `depth`: textured objects spread from z = -1 to z = 0.8, to expose depth-dependent ghosting.
/// Throws lumigraph::Error listing the valid names for any other name.
std::unique_ptr<Scene> make_scene(std::string_view name);

/// The names make_scene accepts.
std::vector<std::string> scene_names();

} // namespace lumigraph
