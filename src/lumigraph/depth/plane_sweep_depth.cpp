// SPDX-License-Identifier: MIT
// Plane-sweep depth estimation, one node per guided-queue item: shifted neighbours, windowed costs, winner-take-all.
#include "lumigraph/depth/plane_sweep_depth.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/render/focal_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph {
namespace {

/// A node image as planar float RGB.
struct PlanarImage {
    int width = 0, height = 0;
    std::vector<float> rgb; ///< [3][height][width]
    const float* channel(int c) const { return rgb.data() + std::size_t(c) * width * height; }
};

void load_planar(const Slab& slab, int i, int k, PlanarImage& out) {
    const SlabGeometry& g = slab.geometry();
    out.width = g.nu;
    out.height = g.nv;
    const std::size_t n = g.node_pixels();
    out.rgb.resize(3 * n);
    const Rgba8* p = slab.node_image(i, k);
    for (std::size_t s = 0; s < n; ++s) {
        out.rgb[s] = p[s].r;
        out.rgb[n + s] = p[s].g;
        out.rgb[2 * n + s] = p[s].b;
    }
}

/// cost[l][j] = sum over RGB of |self(j, l) - other(j + a, l + b)|, `other` bilinear, clamped at its edges; at most
/// `truncation` where that is > 0.
void shifted_difference(const PlanarImage& self, const PlanarImage& other, double a, double b, double truncation,
                        float* cost) {
    const int w = self.width, h = self.height;
    const int ja = int(std::floor(a)), lb = int(std::floor(b));
    const float fa = float(a - ja), fb = float(b - lb);
    const float w00 = (1 - fa) * (1 - fb), w10 = fa * (1 - fb), w01 = (1 - fa) * fb, w11 = fa * fb;
    // Columns whose two taps j + ja, j + ja + 1 are both inside need no clamp.
    const int j_lo = std::clamp(-ja, 0, w), j_hi = std::clamp(w - 1 - ja, j_lo, w);
    std::fill(cost, cost + std::size_t(w) * h, 0.0f);
    for (int c = 0; c < 3; ++c) {
        const float* s = self.channel(c);
        const float* o = other.channel(c);
        for (int l = 0; l < h; ++l) {
            const float* r0 = o + std::size_t(std::clamp(l + lb, 0, h - 1)) * w;
            const float* r1 = o + std::size_t(std::clamp(l + lb + 1, 0, h - 1)) * w;
            const float* sr = s + std::size_t(l) * w;
            float* cr = cost + std::size_t(l) * w;
            const auto edge = [&](int j) {
                const int j0 = std::clamp(j + ja, 0, w - 1), j1 = std::clamp(j + ja + 1, 0, w - 1);
                const float v = w00 * r0[j0] + w10 * r0[j1] + w01 * r1[j0] + w11 * r1[j1];
                cr[j] += std::fabs(sr[j] - v);
            };
            for (int j = 0; j < j_lo; ++j) edge(j);
            const float* a0 = r0 + ja;
            const float* a1 = r1 + ja;
            for (int j = j_lo; j < j_hi; ++j) {
                const float v = w00 * a0[j] + w10 * a0[j + 1] + w01 * a1[j] + w11 * a1[j + 1];
                cr[j] += std::fabs(sr[j] - v);
            }
            for (int j = j_hi; j < w; ++j) edge(j);
        }
    }
    if (truncation > 0) {
        const float cap = float(truncation);
        for (std::size_t q = 0; q < std::size_t(w) * h; ++q) cost[q] = std::min(cost[q], cap);
    }
}

/// In-place min filter of side 2r+1 (clamped at the edges), separable, `tmp` of the same size.
void min_filter(float* image, float* tmp, int w, int h, int r) {
    for (int l = 0; l < h; ++l) {
        const float* row = image + std::size_t(l) * w;
        float* out = tmp + std::size_t(l) * w;
        for (int j = 0; j < w; ++j) {
            float m = row[j];
            for (int d = std::max(0, j - r); d <= std::min(w - 1, j + r); ++d) m = std::min(m, row[d]);
            out[j] = m;
        }
    }
    for (int l = 0; l < h; ++l)
        for (int j = 0; j < w; ++j) {
            float m = tmp[std::size_t(l) * w + j];
            for (int d = std::max(0, l - r); d <= std::min(h - 1, l + r); ++d)
                m = std::min(m, tmp[std::size_t(d) * w + j]);
            image[std::size_t(l) * w + j] = m;
        }
}

/// In-place box sum of side 2r+1 (clamped at the edges: a window is cut, not padded), `tmp` of the same size.
void box_sum(float* image, float* tmp, int w, int h, int r) {
    for (int l = 0; l < h; ++l) {
        const float* row = image + std::size_t(l) * w;
        float* out = tmp + std::size_t(l) * w;
        float sum = 0;
        for (int j = 0; j <= std::min(r, w - 1); ++j) sum += row[j];
        for (int j = 0; j < w; ++j) {
            out[j] = sum;
            if (j + r + 1 < w) sum += row[j + r + 1];
            if (j - r >= 0) sum -= row[j - r];
        }
    }
    std::vector<float> sum(std::size_t(w), 0.0f);
    for (int l = 0; l <= std::min(r, h - 1); ++l)
        for (int j = 0; j < w; ++j) sum[std::size_t(j)] += tmp[std::size_t(l) * w + j];
    for (int l = 0; l < h; ++l) {
        float* out = image + std::size_t(l) * w;
        for (int j = 0; j < w; ++j) out[j] = sum[std::size_t(j)];
        if (l + r + 1 < h) {
            const float* add = tmp + std::size_t(l + r + 1) * w;
            for (int j = 0; j < w; ++j) sum[std::size_t(j)] += add[j];
        }
        if (l - r >= 0) {
            const float* sub = tmp + std::size_t(l - r) * w;
            for (int j = 0; j < w; ++j) sum[std::size_t(j)] -= sub[j];
        }
    }
}

struct Workspace {
    PlanarImage self;
    PlanarImage neighbours[4], far_neighbours[4];
    std::vector<float> cost[4], far_cost[4], tmp, volume;
};

void estimate_node(const Slab& slab, int i, int k, const PlaneSweepOptions& o, Workspace& ws, float* depth) {
    const SlabGeometry& g = slab.geometry();
    const int w = g.nu, h = g.nv;
    const std::size_t n = g.node_pixels();
    const double du = g.uv.width() / g.nu, dv = g.uv.height() / g.nv, ds = g.st.width() / (g.ns - 1);
    const Vec3 self = g.node_position(i, k);
    load_planar(slab, i, k, ws.self);
    // The grid neighbours that exist, whether each has the other neighbour on its axis (s or t) beside it, and with
    // two baselines the node beyond each (twice the disparity: finer in depth, more often occluded).
    Vec3 neighbour[4], far_neighbour[4];
    int axis[4];
    bool paired[4], has_far[4];
    int count = 0;
    const int di[4] = {-1, 1, 0, 0}, dk[4] = {0, 0, -1, 1};
    for (int m = 0; m < 4; ++m) {
        const int mi = i + di[m], mk = k + dk[m];
        if (mi < 0 || mi >= g.ns || mk < 0 || mk >= g.nt) continue;
        load_planar(slab, mi, mk, ws.neighbours[count]);
        neighbour[count] = g.node_position(mi, mk);
        axis[count] = m / 2;
        const int fi = i + 2 * di[m], fk = k + 2 * dk[m];
        has_far[count] = o.baselines > 1 && fi >= 0 && fi < g.ns && fk >= 0 && fk < g.nt;
        if (has_far[count]) {
            load_planar(slab, fi, fk, ws.far_neighbours[count]);
            far_neighbour[count] = g.node_position(fi, fk);
        }
        ++count;
    }
    for (int c = 0; c < count; ++c) {
        paired[c] = false;
        for (int d = 0; d < count; ++d) paired[c] = paired[c] || (d != c && axis[d] == axis[c]);
    }
    const int planes = int(std::floor((o.max_disparity - o.min_disparity) / o.step + 1e-9)) + 1;
    ws.volume.resize(std::size_t(planes) * n);
    ws.tmp.resize(n);
    for (int c = 0; c < count; ++c) ws.cost[c].resize(n), ws.far_cost[c].resize(n);
    const int radius = o.window / 2;
    for (int p = 0; p < planes; ++p) {
        // Disparity in UV samples per node spacing along s -> delta = z / (st_z - z).
        const double delta = (o.min_disparity + p * o.step) * du / ds;
        const double z = delta * g.st_z / (1 + delta);
        // The point at depth z on this node's ray through UV point (0, 0); any UV point gives the same shift.
        const Vec3 point{z / g.st_z * self.x, z / g.st_z * self.y, z};
        for (int c = 0; c < count; ++c) {
            const UvPoint seen = uv_for_node(neighbour[c], point), own = uv_for_node(self, point);
            shifted_difference(ws.self, ws.neighbours[c], (seen.x - own.x) / du, (seen.y - own.y) / dv, o.truncation,
                               ws.cost[c].data());
            box_sum(ws.cost[c].data(), ws.tmp.data(), w, h, radius);
            if (has_far[c]) {
                const UvPoint far_seen = uv_for_node(far_neighbour[c], point);
                shifted_difference(ws.self, ws.far_neighbours[c], (far_seen.x - own.x) / du, (far_seen.y - own.y) / dv,
                                   o.truncation, ws.far_cost[c].data());
                box_sum(ws.far_cost[c].data(), ws.tmp.data(), w, h, radius);
                // The direction's cost: the mean over its two baselines (directions stay comparable at the edges).
                for (std::size_t q = 0; q < n; ++q) ws.cost[c][q] = 0.5f * (ws.cost[c][q] + ws.far_cost[c][q]);
            }
        }
        float* v = ws.volume.data() + std::size_t(p) * n;
        for (std::size_t s = 0; s < n; ++s) {
            // All neighbours but the worst (an occluder hides a point from one side), though never an axis's only
            // one: a texture that varies along one axis only (stripes) is decided by that axis, where the other
            // axis's neighbours match at every depth.
            float sum = 0, worst = 0;
            for (int c = 0; c < count; ++c) {
                sum += ws.cost[c][s];
                if (paired[c]) worst = std::max(worst, ws.cost[c][s]);
            }
            v[s] = sum - worst;
        }
        if (o.shift_radius > 0) {
            // Shiftable windows: each sample takes the best of the windows within shift_radius (means: edge windows
            // are cut), so a window straddling a depth edge does not decide the samples beside the edge.
            for (int l = 0; l < h; ++l)
                for (int j = 0; j < w; ++j) {
                    const int cw = std::min(w - 1, j + radius) - std::max(0, j - radius) + 1;
                    const int ch = std::min(h - 1, l + radius) - std::max(0, l - radius) + 1;
                    v[std::size_t(l) * w + j] /= float(cw * ch);
                }
            min_filter(v, ws.tmp.data(), w, h, o.shift_radius);
        }
    }
    for (std::size_t s = 0; s < n; ++s) {
        int best = 0;
        for (int p = 1; p < planes; ++p)
            if (ws.volume[std::size_t(p) * n + s] < ws.volume[std::size_t(best) * n + s]) best = p;
        double at = best;
        if (best > 0 && best + 1 < planes) {
            const double c0 = ws.volume[std::size_t(best - 1) * n + s], c1 = ws.volume[std::size_t(best) * n + s],
                         c2 = ws.volume[std::size_t(best + 1) * n + s];
            const double curvature = c0 - 2 * c1 + c2;
            if (curvature > 0) at += std::clamp(0.5 * (c0 - c2) / curvature, -0.5, 0.5);
        }
        const double delta = (o.min_disparity + at * o.step) * du / ds;
        depth[s] = float(std::min(delta * g.st_z / (1 + delta), g.st_z * (1 - 1e-6)));
    }
}

void check_options(const LightField& lf, const PlaneSweepOptions& o) {
    if (!std::isfinite(o.min_disparity) || !std::isfinite(o.max_disparity) || !(o.min_disparity < o.max_disparity))
        fail("depth: disparity range [{}, {}] is empty or not finite", o.min_disparity, o.max_disparity);
    if (!(o.step > 0) || (o.max_disparity - o.min_disparity) / o.step > 1024)
        fail("depth: disparity step {} must be > 0 and give at most 1025 planes over [{}, {}]", o.step, o.min_disparity,
             o.max_disparity);
    if (o.window < 1 || o.window > 31 || o.window % 2 == 0) fail("depth: window {} must be odd, 1..31", o.window);
    if (o.baselines < 1 || o.baselines > 2) fail("depth: baselines {} must be 1 or 2", o.baselines);
    if (o.shift_radius < 0 || o.shift_radius > o.window / 2)
        fail("depth: shift radius {} must be 0..{} (half the window {}: every window taken holds the sample)",
             o.shift_radius, o.window / 2, o.window);
    if (!std::isfinite(o.truncation) || (o.truncation != 0 && !(o.truncation >= 1)) || o.truncation > 765)
        fail("depth: truncation {} must be 0 (none) or a cost of 1 .. 765 (8-bit levels summed over RGB)",
             o.truncation);
    for (const Slab& s : lf.slabs()) {
        const SlabGeometry& g = s.geometry();
        const double delta = o.min_disparity * (g.uv.width() / g.nu) / (g.st.width() / (g.ns - 1));
        if (delta <= -0.95)
            fail("depth: disparity {} reaches infinitely far behind the UV plane for this slab (at most {:.3g})",
                 o.min_disparity, -0.95 / ((g.uv.width() / g.nu) / (g.st.width() / (g.ns - 1))));
    }
}

} // namespace

std::string describe(const PlaneSweepOptions& o) {
    std::string text =
        fmt::format("disparity {} .. {} step {}, window {}", o.min_disparity, o.max_disparity, o.step, o.window);
    if (o.baselines > 1) text += fmt::format(", {} baselines", o.baselines);
    if (o.shift_radius > 0) text += fmt::format(", shift radius {}", o.shift_radius);
    if (o.truncation > 0) text += fmt::format(", costs truncated at {}", o.truncation);
    return text;
}

std::vector<std::vector<float>> estimate_depth_plane_sweep(const LightField& lf, const PlaneSweepOptions& options,
                                                           WorkerPool& pool,
                                                           const std::function<void(double fraction)>& progress) {
    check_options(lf, options);
    std::vector<std::vector<float>> depth;
    std::vector<std::size_t> first_node;
    std::size_t nodes = 0;
    for (const Slab& s : lf.slabs()) {
        depth.emplace_back(s.geometry().sample_count(), NAN);
        first_node.push_back(nodes);
        nodes += std::size_t(s.geometry().ns) * s.geometry().nt;
    }
    std::vector<Workspace> workspaces(std::size_t(pool.thread_count()));
    const GuidedForResult run = guided_for(
        pool, nodes,
        [&](std::size_t node, int worker) {
            if (interrupt_requested()) return false;
            std::size_t s = 0;
            while (s + 1 < first_node.size() && node >= first_node[s + 1]) ++s;
            const SlabGeometry& g = lf.slab(int(s)).geometry();
            const std::size_t local = node - first_node[s];
            const int i = int(local % std::size_t(g.ns)), k = int(local / std::size_t(g.ns));
            estimate_node(lf.slab(int(s)), i, k, options, workspaces[std::size_t(worker)],
                          depth[s].data() + local * g.node_pixels());
            return true;
        },
        [&](std::size_t finished) {
            if (progress) progress(double(finished) / double(nodes));
        });
    if (progress && run.finished == nodes) progress(1.0);
    return depth;
}

LightField with_estimated_depth(const LightField& light_field, const PlaneSweepOptions& options, WorkerPool& pool,
                                const std::function<void(double fraction)>& progress) {
    std::vector<std::vector<float>> depth = estimate_depth_plane_sweep(light_field, options, pool, progress);
    throw_if_interrupted("depth estimation stopped; nothing written");
    std::vector<Slab> slabs = light_field.slabs();
    for (std::size_t s = 0; s < slabs.size(); ++s)
        slabs[s].set_depth(std::make_shared<const std::vector<float>>(std::move(depth[s])), DepthOrigin::estimated,
                           "depth estimation");
    return LightField(std::move(slabs));
}

} // namespace lumigraph
