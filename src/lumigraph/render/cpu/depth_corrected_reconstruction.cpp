// SPDX-License-Identifier: MIT
// Depth-corrected reconstruction per ray in double precision: the oracle of --depth stored, which rt and sw run in SIMD
// lanes with these operations (depth_lanes.cpp).
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"

#include "lumigraph/render/cpu/depth_lanes.h"
#include "lumigraph/render/focal_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph {
namespace {

/// Node image (i, k)'s depth map over the taps of some (mu, nu): bilinear over the known samples of the four, or the
/// nearest known one where they straddle an edge in depth (more than `edge` apart), so an interpolated depth never
/// floats between a foreground and a background. NaN where none is known.
double depth_over_taps(const float* d, const BilinearTaps& taps, double edge) {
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

/// Node (i, k)'s image over the taps of (mu, nu), bilinear over the samples whose depth lies within `edge` of the
/// ray's depth z only (with `far`, over its misses), so that at a silhouette a ray on the foreground blends no
/// background samples into it, nor a ray on the background foreground ones. Where none does: all four, or with `far`
/// nothing (nullopt).
std::optional<Color4> surface_colour(const Slab& slab, int i, int k, const BilinearTaps& taps, double z, double edge,
                                     bool far) {
    const float* d = slab.node_depth(i, k);
    const Rgba8* img = slab.node_image(i, k);
    double w[4], total = 0;
    for (int t = 0; t < 4; ++t) {
        const float dz = d[taps.at[t]];
        w[t] = (std::isnan(dz) ? far : std::abs(dz - z) <= edge) ? taps.weight[t] : 0;
        total += w[t];
    }
    if (!(total > 0)) {
        if (far) return std::nullopt;
        std::copy(taps.weight, taps.weight + 4, w); // bilinear_uv's sum
        total = 1;
    }
    Color4 c{};
    const double inverse = 1 / total; // (one division, not four)
    for (int t = 0; t < 4; ++t) {
        const Rgba8 p = img[taps.at[t]];
        const double f = w[t] * inverse;
        c[0] += f * p.r;
        c[1] += f * p.g;
        c[2] += f * p.b;
        c[3] += f * p.a;
    }
    return c;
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

using depth_rule::far_z;
using depth_rule::is_far;
using depth_rule::same_surface;

/// The ray's point at depth z as the nodes look it up. The line from node n (on the ST plane) through it meets the UV
/// plane at k p + (1 - k) n, k = st_z / (st_z - z) the same for every node, so each node's continuous sample indices
/// are affine in its indices: mu = mu0 + i mu_step, nu = nu0 + k nu_step, found once per depth instead of a node
/// position and two divisions per node (docs/depth.md).
struct DepthPoint {
    double x = 0, y = 0, z = 0, k = 1;
    double mu0 = 0, mu_step = 0, nu0 = 0, nu_step = 0;
};

DepthPoint depth_point(const SlabGeometry& g, const RayInSlab& r, double z) {
    DepthPoint p{r.x_at(z, g.st_z), r.y_at(z, g.st_z), z, g.st_z / (g.st_z - z)};
    const double su = g.nu / g.uv.width(), sv = g.nv / g.uv.height();
    const double node_dx = g.st.width() / (g.ns - 1), node_dy = g.st.height() / (g.nt - 1);
    p.mu0 = (p.k * p.x + (1 - p.k) * g.st.x0 - g.uv.x0) * su - 0.5;
    p.mu_step = (1 - p.k) * node_dx * su;
    p.nu0 = (p.k * p.y + (1 - p.k) * g.st.y0 - g.uv.y0) * sv - 0.5;
    p.nu_step = (1 - p.k) * node_dy * sv;
    return p;
}

/// Node (i, k)'s continuous sample indices of p.
void node_lookup(const DepthPoint& p, int i, int k, double& mu, double& nu) {
    mu = p.mu0 + i * p.mu_step;
    nu = p.nu0 + k * p.nu_step;
}

/// Node (i, k)'s fixed point along the ray: a depth z at which the node's own map, looked up where the line from it
/// through the ray's point at z meets the UV plane, gives z back (to `edge`), from `start` (its depth at the ray's UV
/// point). NaN where it has none after three steps.
double node_fixed_point(const Slab& slab, const RayInSlab& r, int i, int k, double start, double edge) {
    const SlabGeometry& g = slab.geometry();
    const float* d = slab.node_depth(i, k);
    auto depth_seen = [&](double z) {
        double mu = 0, nu = 0;
        node_lookup(depth_point(g, r, z), i, k, mu, nu);
        return depth_over_taps(d, bilinear_taps(g, mu, nu), edge);
    };
    double z = start;
    for (int iteration = 0; iteration < depth_rule::fixed_point_steps && !std::isnan(z); ++iteration) {
        const double next = depth_seen(z);
        if (std::abs(next - z) <= depth_rule::fixed_point_tolerance * g.st_z) return next;
        z = next;
    }
    if (std::isnan(z)) return NAN;
    return std::abs(depth_seen(z) - z) <= edge ? z : NAN;
}

RayDepth depth_proxy(const Slab& slab, const SlabHit& hit, const RayInSlab& r, int vote_radius) {
    RayDepth out;
    if (!slab.has_depth()) return out;
    const SlabGeometry& g = slab.geometry();
    const double edge = same_surface * g.st_z;
    // Candidates: each of the four nodes around the ray's ST point contributes the surface it finds on the ray (its
    // fixed point) and the depth it sees at the ray's UV point. The ray meets the nearest (largest z) that is there:
    // a node that sees past a foreground edge must not hide it. Whether a surface is there is put to a vote of the
    // (2 r)^2 nodes around the ray's ST point (r = vote_radius), each weighted by a tent of radius r in sigma and tau
    // (continuous as the ray moves; nodes past the grid's edge repeat its last), each of its samples by its bilinear
    // weight where the node looks for the surface: a sample at the surface's depth votes for it, one farther (or a
    // miss) against, one nearer (occluding the surface from that node) abstains. A node's map places an edge only to
    // within a sample; the nodes see it at different phases (their disparity), so their votes together place it to a
    // fraction of one, the finer the more nodes vote: the share falls from 1 to 0 over about a sample across the edge,
    // sharpened by r (docs/depth.md).
    const int i0 = std::clamp(int(std::floor(hit.sigma)), 0, g.ns - 2),
              k0 = std::clamp(int(std::floor(hit.tau)), 0, g.nt - 2);
    double candidates[8];
    int count = 0;
    const BilinearTaps at_ray = bilinear_taps(g, hit.mu, hit.nu); // every node's lookup of the ray's own UV point
    for (int n = 0; n < 4; ++n) {
        const double start = depth_over_taps(slab.node_depth(i0 + n % 2, k0 + n / 2), at_ray, edge);
        const double fixed = node_fixed_point(slab, r, i0 + n % 2, k0 + n / 2, start, edge);
        if (!std::isnan(fixed)) candidates[count++] = fixed;
        if (!std::isnan(start)) candidates[count++] = start;
    }
    for (int c = 1; c < count; ++c) // nearest first (largest z); an insertion sort of at most eight
        for (int b = c; b > 0 && candidates[b] > candidates[b - 1]; --b) std::swap(candidates[b], candidates[b - 1]);
    // Inside a surface (most rays): the four nodes find it and see it at the ray's UV point, all within the
    // same-surface tolerance. No edge is near enough to put to a vote.
    if (count == 8 && candidates[0] - candidates[7] <= edge) {
        out.z = candidates[0];
        return out;
    }
    // The share of the vote for a surface at z, and the depth the largest sample voting against it sees (far_z for a
    // miss), what lies behind z on the ray if it is not there.
    struct Vote {
        double share = 0, behind = 0;
        bool counted = false; ///< some sample voted (none where every lookup left its image or abstained)
    };
    auto vote_for = [&](double z) {
        double yes = 0, no = 0, largest_no = 0;
        Vote v;
        v.behind = far_z(g);
        const DepthPoint at = depth_point(g, r, z);
        const int side = 2 * vote_radius, first = 1 - vote_radius; // the nodes i0 + first .. i0 + vote_radius
        const double reach = vote_radius;
        for (int n = 0; n < side * side; ++n) {
            double mu = 0, nu = 0;
            const int ui = i0 + first + n % side, uk = k0 + first + n / side;
            const int i = std::clamp(ui, 0, g.ns - 1), k = std::clamp(uk, 0, g.nt - 1);
            const double node =
                std::max(0.0, reach - std::abs(ui - hit.sigma)) * std::max(0.0, reach - std::abs(uk - hit.tau));
            node_lookup(at, i, k, mu, nu);
            if (!(mu >= -0.5 && mu <= g.nu - 0.5 && nu >= -0.5 && nu <= g.nv - 0.5)) continue; // outside its image
            const float* d = slab.node_depth(i, k);
            const BilinearTaps taps = bilinear_taps(g, mu, nu);
            for (int t = 0; t < 4; ++t) {
                const float seen = d[taps.at[t]];
                const double w = node * taps.weight[t];
                if (std::abs(seen - z) <= edge) {
                    yes += w;
                } else if (!(seen > z)) { // NaN: the node's ray met nothing there
                    no += w;
                    if (w > largest_no) largest_no = w, v.behind = std::isnan(seen) ? far_z(g) : double(seen);
                }
            }
        }
        v.counted = yes + no > 0;
        v.share = v.counted ? std::clamp(0.5 + reach * (yes / (yes + no) - 0.5), 0.0, 1.0) : 0.0;
        return v;
    };
    out.z = far_z(g);
    double best_share = -1, best_behind = 0;
    bool best_counted = false;
    for (int c = 0; c < count; ++c) {
        if (c > 0 && candidates[c - 1] - candidates[c] <= 1e-9 * g.st_z) continue;
        const Vote v = vote_for(candidates[c]);
        if (v.share >= 0.5) {
            out.z = candidates[c];
            if (out.front_z - out.z <= edge) out.front_weight = 0; // the same surface
            if (out.front_weight == 0 && v.share < 1) {
                // Its own edge within a sample of the ray: what lies behind it takes the rest of the vote.
                out.front_z = out.z;
                out.front_weight = v.share;
                out.z = v.behind;
            }
            return out;
        }
        if (v.share > out.front_weight || best_share < 0) {
            out.front_z = candidates[c];
            out.front_weight = v.share;
            best_share = v.share;
            best_behind = v.behind;
            best_counted = v.counted;
        }
    }
    if (best_share < 0) return out; // no node knows a depth here (NaN everywhere): a miss
    // No surface won its vote. Where the best supported one lost to a miss (its largest vote against saw NaN), the
    // ray leaves it for nothing (a silhouette against the void of a synthetic scene); otherwise the depth maps are
    // unsure of this ray (estimated ones are noisy) or no sample voted at all, and it takes the best supported one.
    if (!best_counted || !is_far(g, best_behind)) {
        out.z = out.front_z;
        out.front_weight = 0;
    }
    return out;
}

/// The depth-corrected colour of the ray on the surface at depth z (far_z: the samples of a miss).
Color4 surface_at(const Slab& slab, Basis basis, const SlabHit& hit, const RayInSlab& r, double z) {
    const SlabGeometry& g = slab.geometry();
    NodeWeight w[max_basis_nodes];
    const int n = st_weights(basis, float(hit.sigma), float(hit.tau), g.ns, g.nt, w);
    const double edge = same_surface * g.st_z;
    const bool far = is_far(g, z);
    const DepthPoint at = depth_point(g, r, z);
    Color4 sum{};
    double total = 0;
    for (int j = 0; j < n; ++j) {
        if (w[j].weight == 0) continue;
        double mu = 0, nu = 0;
        node_lookup(at, w[j].i, w[j].k, mu, nu);
        const BilinearTaps taps = bilinear_taps(g, mu, nu);
        const std::optional<Color4> c = surface_colour(slab, w[j].i, w[j].k, taps, z, edge, far);
        if (!c) continue; // a miss this node has no sample of
        // Occluded from this node: what it sees there lies clearly nearer to it (larger z) than the ray's surface.
        const double seen = depth_over_taps(slab.node_depth(w[j].i, w[j].k), taps, edge);
        const double weight = !far && seen > z + edge ? w[j].weight / depth_rule::occluded_weight_divisor : w[j].weight;
        for (int ch = 0; ch < 4; ++ch) sum[ch] += weight * (*c)[ch];
        total += weight;
    }
    if (total > 0)
        for (double& c : sum) c *= 1 / total;
    return sum; // a miss no node has a sample of: (0, 0, 0, 0), as a miss's samples are
}

} // namespace

Color4 shade_with_depth(const Slab& slab, Basis basis, const SlabHit& hit, int vote_radius) {
    if (!slab.has_depth()) return shade_plain(slab, basis, hit);
    const RayInSlab r = ray_in_slab(slab.geometry(), hit);
    const RayDepth d = depth_proxy(slab, hit, r, vote_radius);
    Color4 c = surface_at(slab, basis, hit, r, d.z);
    if (d.front_weight > 0) {
        // An edge the nodes place within a sample: the expected colour over their vote, not a guess at one side.
        const Color4 front = surface_at(slab, basis, hit, r, d.front_z);
        for (int ch = 0; ch < 4; ++ch) c[ch] += d.front_weight * (front[ch] - c[ch]);
    }
    return c;
}

RayDepth ray_depth(const Slab& slab, const SlabHit& hit, int vote_radius) {
    if (!slab.has_depth()) return {};
    return depth_proxy(slab, hit, ray_in_slab(slab.geometry(), hit), vote_radius);
}

std::optional<Color4> reconstruct_ray_with_depth(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray,
                                                 int vote_radius) {
    SlabHit hit{};
    const int best = choose_slab(lf, eye, ray, hit);
    if (best < 0) return std::nullopt;
    return shade_with_depth(lf.slab(best), basis, hit, vote_radius);
}

Image reconstruct_reference_with_depth(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background,
                                       int vote_radius) {
    Image out(camera.width, camera.height);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            out.at(x, y) = rounded_rgba8(
                reconstruct_ray_with_depth(lf, basis, camera.eye, camera.ray_direction(x + 0.5, y + 0.5), vote_radius),
                background);
    return out;
}

void block_hits(const LightField& lf, const std::vector<Camera>& slab_cameras, int x0, int x1, int y0, int y1,
                BlockHits& out) {
    // The slab rule per pixel, with each slab's camera mapped into its space once per block instead of once per ray.
    out.hits.resize(lf.slabs().size());
    out.pixels.resize(lf.slabs().size());
    for (std::size_t s = 0; s < out.hits.size(); ++s) {
        out.hits[s].clear();
        out.pixels[s].clear();
    }
    const std::int64_t width = slab_cameras.empty() ? 0 : slab_cameras[0].width;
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
            if (best < 0) continue;
            out.hits[std::size_t(best)].push_back(hit);
            out.pixels[std::size_t(best)].push_back(std::int64_t(y) * width + x);
        }
}

std::int64_t reconstruct_block_with_depth(const LightField& lf, Basis basis, int vote_radius, const Camera& camera,
                                          std::uint32_t background, int x0, int x1, int y0, int y1,
                                          std::uint32_t* out) {
    // Each slab's rays shaded together (detail::shade_hits_with_depth: SIMD lanes where they can).
    std::vector<Camera> slab_cameras;
    for (const Slab& slab : lf.slabs()) slab_cameras.push_back(slab_camera(slab.geometry(), camera));
    for (int y = y0; y < y1; ++y)
        std::fill(out + std::size_t(y) * camera.width + x0, out + std::size_t(y) * camera.width + x1, background);
    BlockHits block;
    block_hits(lf, slab_cameras, x0, x1, y0, y1, block);
    std::int64_t covered = 0;
    std::vector<std::uint32_t> words;
    for (std::size_t s = 0; s < block.hits.size(); ++s) {
        const std::vector<SlabHit>& hits = block.hits[s];
        words.resize(hits.size());
        detail::shade_hits_with_depth(lf.slab(int(s)), basis, vote_radius, hits.data(), int(hits.size()), words.data());
        for (std::size_t n = 0; n < words.size(); ++n) out[block.pixels[s][n]] = words[n];
        covered += std::int64_t(hits.size());
    }
    return covered;
}

} // namespace lumigraph
