// SPDX-License-Identifier: MIT
// The per-frame ray set-up of one slab.
#include "lumigraph/render/slab_ray_setup.h"

#include "lumigraph/render/slab_rule.h"

namespace lumigraph {

SlabRaySetup make_slab_ray_setup(const SlabGeometry& g, const Camera& world_camera) {
    const Camera c = slab_camera(g, world_camera);
    SlabRaySetup s;
    const Vec3 r0 = c.film_origin + 0.5 * c.film_x + 0.5 * c.film_y - c.eye;
    for (int a = 0; a < 3; ++a) {
        s.r0[a] = float(r0[a]);
        s.dx[a] = float(c.film_x[a]);
        s.dy[a] = float(c.film_y[a]);
    }
    // S = E.x + R.x * lambda_st with lambda_st = (d - E.z) / R.z; U likewise with lambda_uv = -E.z / R.z.
    const double sigma_scale = (g.ns - 1) / g.st.width(), tau_scale = (g.nt - 1) / g.st.height();
    const double mu_scale = g.nu / g.uv.width(), nu_scale = g.nv / g.uv.height();
    s.sigma_a = float((c.eye.x - g.st.x0) * sigma_scale);
    s.sigma_b = float((g.st_z - c.eye.z) * sigma_scale);
    s.tau_a = float((c.eye.y - g.st.y0) * tau_scale);
    s.tau_b = float((g.st_z - c.eye.z) * tau_scale);
    s.mu_a = float((c.eye.x - g.uv.x0) * mu_scale - 0.5);
    s.mu_b = float(-c.eye.z * mu_scale);
    s.nu_a = float((c.eye.y - g.uv.y0) * nu_scale - 0.5);
    s.nu_b = float(-c.eye.z * nu_scale);
    s.ns = g.ns;
    s.nt = g.nt;
    s.nu = g.nu;
    s.nv = g.nv;
    s.node_texels = std::int32_t(g.node_pixels());
    s.eye_can_see = eye_can_see_slab(g, c.eye);
    return s;
}

} // namespace lumigraph
