// SPDX-License-Identifier: MIT
// The per-frame ray set-up of one slab.
#include "lumigraph/render/slab_ray_setup.h"

#include "lumigraph/core/error.h"
#include "lumigraph/lightfield/aperture_kernel.h"
#include "lumigraph/render/focal_surface.h"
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
    if (c.has_lens()) {
        if (!focal_plane_usable(g, c.focal_plane_z))
            fail(
                "camera focal_plane_z = {} lies on a slab's ST plane (z = {}): the nodes' lines through it never reach "
                "the UV plane",
                c.focal_plane_z, g.st_z);
        s.lens = true;
        s.aperture_scale = float(aperture_scale(c.aperture));
        if (c.eye.z != 0) {
            // mu = mu_a + mu_b q, so q = (mu - mu_a) / mu_b (mu_b = -E.z * mu_scale is not 0 where the slab can see).
            const FocalPlaneIndices f = focal_plane_indices(g, c.eye, c.focal_plane_z);
            const double mu_a = (c.eye.x - g.uv.x0) * mu_scale - 0.5, mu_b = -c.eye.z * mu_scale;
            const double nu_a = (c.eye.y - g.uv.y0) * nu_scale - 0.5, nu_b = -c.eye.z * nu_scale;
            s.lens_mu_b = float(f.mu_b / mu_b);
            s.lens_mu_a = float(f.mu_a - f.mu_b / mu_b * mu_a);
            s.lens_mu_node = float(f.mu_node);
            s.lens_nu_b = float(f.nu_b / nu_b);
            s.lens_nu_a = float(f.nu_a - f.nu_b / nu_b * nu_a);
            s.lens_nu_node = float(f.nu_node);
        }
    }
    return s;
}

} // namespace lumigraph
