// SPDX-License-Identifier: MIT
// Depth-corrected reconstruction per ray in double precision: rt's --depth stored path and its oracle.
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"

#include "lumigraph/render/focal_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph {
namespace {

/// Node (i, k)'s depth map at continuous sample indices (mu, nu): bilinear over the known samples of the four around
/// it, or the nearest known one where they straddle an edge in depth (more than `edge` apart), so an interpolated
/// depth never floats between a foreground and a background. NaN where none is known.
double node_depth_at(const Slab& slab, int i, int k, double mu, double nu, double edge) {
    const float* d = slab.node_depth(i, k);
    const BilinearTaps taps = bilinear_taps(slab.geometry(), mu, nu);
    const float z[4] = {d[taps.at[0]], d[taps.at[1]], d[taps.at[2]], d[taps.at[3]]};
    const double* w = taps.weight;
    double sum = 0, weight = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo, best_w = -1, nearest = NAN;
    for (int n = 0; n < 4; ++n) {
        if (std::isnan(z[n])) continue;
        sum += w[n] * z[n];
        weight += w[n];
        lo = std::min(lo, double(z[n]));
        hi = std::max(hi, double(z[n]));
        if (w[n] > best_w) best_w = w[n], nearest = z[n];
    }
    if (weight <= 0) return NAN;
    return hi - lo > edge ? nearest : sum / weight;
}

struct RayInSlab {
    double st_x, st_y, uv_x, uv_y; ///< the ray's crossings of the ST and UV planes (slab space)
    /// The ray's point at depth z: linear between the UV (z = 0) and ST (z = st_z) crossings.
    double x_at(double z, double st_z) const { return uv_x + z / st_z * (st_x - uv_x); }
    double y_at(double z, double st_z) const { return uv_y + z / st_z * (st_y - uv_y); }
};

RayInSlab ray_in_slab(const SlabGeometry& g, const SlabHit& hit) {
    return {g.st.x0 + hit.sigma * g.st.width() / (g.ns - 1), g.st.y0 + hit.tau * g.st.height() / (g.nt - 1),
            g.uv.x0 + (hit.mu + 0.5) * g.uv.width() / g.nu, g.uv.y0 + (hit.nu + 0.5) * g.uv.height() / g.nv};
}

/// Depth differences below this (slab space, as a fraction of st_z) are one surface.
constexpr double same_surface = 0.03;

/// Node (i, k)'s continuous sample indices of the ray's point at depth z.
void node_lookup(const SlabGeometry& g, const RayInSlab& r, int i, int k, double z, double& mu, double& nu) {
    const UvPoint p = uv_for_node(g.node_position(i, k), {r.x_at(z, g.st_z), r.y_at(z, g.st_z), z});
    mu = g.mu_of(p.x);
    nu = g.nu_of(p.y);
}

/// Node (i, k)'s fixed point along the ray: a depth z at which the node's own map, looked up where the line from it
/// through the ray's point at z meets the UV plane, gives z back (to `edge`). NaN where it has none after three steps.
double node_fixed_point(const Slab& slab, const SlabHit& hit, const RayInSlab& r, int i, int k, double edge) {
    const SlabGeometry& g = slab.geometry();
    double z = node_depth_at(slab, i, k, hit.mu, hit.nu, edge);
    for (int iteration = 0; iteration < 3 && !std::isnan(z); ++iteration) {
        double mu = 0, nu = 0;
        node_lookup(g, r, i, k, z, mu, nu);
        const double next = node_depth_at(slab, i, k, mu, nu, edge);
        if (std::abs(next - z) <= 1e-4 * g.st_z) return next;
        z = next;
    }
    if (std::isnan(z)) return NAN;
    double mu = 0, nu = 0;
    node_lookup(g, r, i, k, z, mu, nu);
    return std::abs(node_depth_at(slab, i, k, mu, nu, edge) - z) <= edge ? z : NAN;
}

double depth_proxy(const Slab& slab, const SlabHit& hit, const RayInSlab& r) {
    if (!slab.has_depth()) return 0;
    const SlabGeometry& g = slab.geometry();
    const double edge = same_surface * g.st_z;
    // The four nodes around the ray's ST point each find the surface they see on the ray; the ray meets the one
    // nearest the eye first (the largest z): a node that sees past a foreground edge must not hide it.
    const int i0 = std::clamp(int(std::floor(hit.sigma)), 0, g.ns - 2),
              k0 = std::clamp(int(std::floor(hit.tau)), 0, g.nt - 2);
    double best = NAN;
    for (int dk = 0; dk < 2; ++dk)
        for (int di = 0; di < 2; ++di) {
            const double z = node_fixed_point(slab, hit, r, i0 + di, k0 + dk, edge);
            if (!std::isnan(z) && (std::isnan(best) || z > best)) best = z;
        }
    if (!std::isnan(best)) return best;
    const int i = std::clamp(int(std::lround(hit.sigma)), 0, g.ns - 1);
    const int k = std::clamp(int(std::lround(hit.tau)), 0, g.nt - 1);
    const double z = node_depth_at(slab, i, k, hit.mu, hit.nu, edge);
    return std::isnan(z) ? 0 : z;
}

/// The depth-corrected colour of the ray that meets `slab` at `hit`.
Color4 shade_with_depth(const Slab& slab, Basis basis, const SlabHit& hit) {
    const SlabGeometry& g = slab.geometry();
    if (!slab.has_depth()) return shade_plain(slab, basis, hit);
    NodeWeight w[max_basis_nodes];
    const int n = st_weights(basis, float(hit.sigma), float(hit.tau), g.ns, g.nt, w);
    const RayInSlab r = ray_in_slab(g, hit);
    const double z = depth_proxy(slab, hit, r);
    const double edge = same_surface * g.st_z;
    Color4 sum{};
    double total = 0;
    for (int j = 0; j < n; ++j) {
        if (w[j].weight == 0) continue;
        double mu = 0, nu = 0;
        node_lookup(g, r, w[j].i, w[j].k, z, mu, nu);
        // Occluded from this node: what it sees there lies clearly nearer to it (larger z) than the ray's surface.
        const double seen = node_depth_at(slab, w[j].i, w[j].k, mu, nu, edge);
        const double weight = seen > z + edge ? w[j].weight / 64 : w[j].weight;
        const Color4 c = bilinear_uv(slab, w[j].i, w[j].k, mu, nu);
        for (int ch = 0; ch < 4; ++ch) sum[ch] += weight * c[ch];
        total += weight;
    }
    if (total > 0)
        for (double& c : sum) c /= total;
    return sum;
}

} // namespace

std::optional<Color4> reconstruct_ray_with_depth(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray) {
    SlabHit hit{};
    const int best = choose_slab(lf, eye, ray, hit);
    if (best < 0) return std::nullopt;
    return shade_with_depth(lf.slab(best), basis, hit);
}

Image reconstruct_reference_with_depth(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background) {
    Image out(camera.width, camera.height);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            out.at(x, y) = rounded_rgba8(
                reconstruct_ray_with_depth(lf, basis, camera.eye, camera.ray_direction(x + 0.5, y + 0.5)), background);
    return out;
}

std::int64_t reconstruct_block_with_depth(const LightField& lf, Basis basis, const Camera& camera,
                                          std::uint32_t background, int x0, int x1, int y0, int y1,
                                          std::uint32_t* out) {
    // The slab rule per pixel, with each slab's camera mapped into its space once per block instead of once per ray.
    std::vector<Camera> slab_cameras;
    for (const Slab& slab : lf.slabs()) slab_cameras.push_back(slab_camera(slab.geometry(), camera));
    std::int64_t covered = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            SlabHit hit{};
            const int best = choose_slab_of(
                lf,
                [&](int s, Vec3& eye, Vec3& ray) {
                    eye = slab_cameras[std::size_t(s)].eye;
                    ray = slab_cameras[std::size_t(s)].ray_direction(x + 0.5, y + 0.5);
                },
                hit);
            std::uint32_t& pixel = out[std::size_t(y) * camera.width + x];
            if (best < 0) {
                pixel = background;
                continue;
            }
            ++covered;
            pixel = pack_rgba(rounded_rgba8(shade_with_depth(lf.slab(best), basis, hit), {}));
        }
    return covered;
}

} // namespace lumigraph
