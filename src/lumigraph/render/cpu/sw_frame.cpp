// SPDX-License-Identifier: MIT
// Per-frame set-up of the shear-warp method: contributing UV region, intermediate resolution and the warp's mapping.
#include "lumigraph/render/cpu/sw_frame.h"

#include "lumigraph/render/slab_rule.h"
#include "lumigraph/render/visible_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph::detail {
namespace {

/// Lays one axis of the intermediate grid over [lo, hi] (UV-plane coordinates) with texels `pitch` apart. The line
/// from the eye's coordinate `e` through U meets the ST plane at S = e + f (U - e); `uv0`, `uv_scale` give
/// mu = (U - uv0) uv_scale - 0.5; `st0`, `st_scale` give sigma = (S - st0) st_scale. Texel 0 is placed where mu is an
/// integer, so at a whole number of texels per UV sample every UV texel centre (a knot of the bilinear UV
/// reconstruction) is a texel.
struct Axis {
    int count = 0;
    double origin = 0, pitch = 0;
    double sigma_a = 0, sigma_b = 0, mu_a = 0, mu_b = 0;
};
Axis lay_axis(double lo, double hi, double pitch, double f, double e, double uv0, double uv_scale, double st0,
              double st_scale) {
    auto mu_of = [&](double u) { return (u - uv0) * uv_scale - 0.5; };
    auto u_of = [&](double mu) { return (mu + 0.5) / uv_scale + uv0; };
    Axis a;
    for (int attempt = 0; attempt < 2; ++attempt) {
        const double step = pitch * uv_scale; // mu per texel
        const double first = std::floor(mu_of(lo) - sw_margin_texels * step);
        const double span = (mu_of(hi) - first) / step;
        a.count = int(std::ceil(std::min(span, double(sw_max_intermediate_side)))) + sw_margin_texels + 1;
        a.origin = u_of(first);
        a.pitch = pitch;
        a.sigma_a = (e + f * (a.origin - e) - st0) * st_scale;
        a.sigma_b = f * pitch * st_scale;
        a.mu_a = first;
        a.mu_b = step;
        if (a.count <= sw_max_intermediate_side) break;
        pitch = (hi - lo) / (sw_max_intermediate_side - 4 * sw_margin_texels - 2);
    }
    a.count = std::min(a.count, sw_max_intermediate_side);
    return a;
}

/// The largest ST step per intermediate texel times the slab's node contrast (levels) that the resolution rule allows.
constexpr double sw_blend_budget = 2.0;

/// Entries past the end of the pieces' tables: the widest float vector (AVX-512) of the kernels.
constexpr std::size_t sw_table_padding = 16;

/// The constant basis's pieces along one axis (SwSlabSetup): for every node m whose cell [m - 1/2, m + 1/2) meets the
/// grid's sigma range, grid columns from the cell's start to its end, widened by sw_piece_margin_texels and cut to the
/// grid; returns the stored count. `nodes` is ns (or nt).
int cut_pieces(const Axis& a, int nodes, std::vector<float>& sigma, std::vector<float>& mu,
               std::vector<std::int32_t>& offset) {
    const double sa = a.sigma_a, sb = a.sigma_b; // sigma of grid column i: sa + sb i (sb < 0: eye between the planes)
    auto node_of = [&](double x) {
        return int(std::min(std::floor(std::clamp(x, 0.0, nodes - 1.0) + 0.5), nodes - 1.0));
    };
    auto column_of = [&](double x) { return std::clamp((x - sa) / sb, -1.0, double(a.count)); };
    const int m_first = node_of(sa), m_last = node_of(sa + sb * (a.count - 1));
    const int dir = m_last >= m_first ? 1 : -1;
    offset.assign(std::size_t(nodes), 0);
    sigma.clear();
    mu.clear();
    for (int m = m_first;; m += dir) {
        int from = 0, to = a.count - 1;
        if (sb != 0) {
            const double c0 = column_of(m - 0.5), c1 = column_of(m + 0.5);
            if (m != m_first) from = std::max(0, int(std::floor(std::min(c0, c1))) - sw_piece_margin_texels);
            if (m != m_last) to = std::min(a.count - 1, int(std::ceil(std::max(c0, c1))) + sw_piece_margin_texels);
        }
        offset[std::size_t(m)] = std::int32_t(sigma.size()) - from;
        for (int i = from; i <= to; ++i) {
            sigma.push_back(float(m));
            mu.push_back(float(a.mu_a + a.mu_b * i));
        }
        if (m == m_last) break;
    }
    const int lo = std::min(m_first, m_last), hi = std::max(m_first, m_last);
    for (int m = 0; m < lo; ++m) offset[std::size_t(m)] = offset[std::size_t(lo)];
    for (int m = hi + 1; m < nodes; ++m) offset[std::size_t(m)] = offset[std::size_t(hi)];
    const int count = int(sigma.size());
    // A row's last SIMD vector reads up to a vector's width past the end (row_vectors-inl.h).
    sigma.resize(sigma.size() + sw_table_padding, sigma.back());
    mu.resize(mu.size() + sw_table_padding, mu.back());
    return count;
}

/// Texels per UV sample along one axis: enough that the ST step per texel times the slab's node contrast stays within
/// sw_blend_budget, an integer so that the UV samples stay on texels, at most sw_max_texels_per_sample.
int texels_per_sample(double st_step_per_sample, double contrast) {
    return int(std::clamp(std::ceil(st_step_per_sample * contrast / sw_blend_budget), 1.0, sw_max_texels_per_sample));
}

/// SwSlabSetup::row_begin and row_end for the film of `c` (slab space): the film's footprint on the UV plane is the
/// convex quadrilateral of its corner pixels' rays (all four reach the plane: the rays' z is affine over the film), and
/// a pixel reads grid rows floor(gy) and floor(gy) + 1, so row j serves the pixels with gy in (j - 1, j + 1); one more
/// row and sw_margin_texels columns either way cover float's rounding of the warp's coordinates.
void cut_rows_to_footprint(const Camera& c, SwSlabSetup& w) {
    struct Point {
        double x, y;
    };
    double corners[4][2];
    if (!film_corners_on_plane(c, 0.0, 0.5, corners)) return;
    Point quad[4];
    for (int n = 0; n < 4; ++n) {
        quad[n] = {(corners[n][0] - w.origin_x) / w.pitch_x, (corners[n][1] - w.origin_y) / w.pitch_y};
        if (!std::isfinite(quad[n].x) || !std::isfinite(quad[n].y)) return;
    }
    w.row_begin.assign(std::size_t(w.height), 0);
    w.row_end.assign(std::size_t(w.height), 0);
    for (int j = 0; j < w.height; ++j) {
        const double ya = j - 2.0, yb = j + 2.0;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int n = 0; n < 4; ++n) {
            const Point p = quad[n], q = quad[(n + 1) % 4];
            if (p.y >= ya && p.y <= yb) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
            for (const double y : {ya, yb})
                if ((p.y - y) * (q.y - y) < 0) {
                    const double x = p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y);
                    lo = std::min(lo, x), hi = std::max(hi, x);
                }
        }
        if (!(lo <= hi)) continue; // the band misses the footprint
        const double begin = std::floor(lo) - sw_margin_texels, end = std::floor(hi) + 2 + sw_margin_texels;
        w.row_begin[std::size_t(j)] = std::int32_t(std::clamp(begin, 0.0, double(w.width)));
        w.row_end[std::size_t(j)] = std::int32_t(std::clamp(end, double(w.row_begin[std::size_t(j)]), double(w.width)));
    }
}

} // namespace

std::int64_t reconstructed_texels(const SwSlabSetup& w) {
    if (w.row_begin.empty()) return std::int64_t(w.width) * w.height;
    std::int64_t n = 0;
    for (std::size_t j = 0; j < w.row_begin.size(); ++j) n += w.row_end[j] - w.row_begin[j];
    return n;
}

std::size_t node_contrast_stride(const SlabGeometry& g) {
    const std::size_t pairs = std::size_t(g.ns - 1) * g.nt + std::size_t(g.nt - 1) * g.ns;
    return std::max<std::size_t>(1, pairs * g.node_pixels() / (1u << 20)) | 1;
}

std::vector<Rgba8> node_contrast_samples(const Slab& slab) {
    const SlabGeometry& g = slab.geometry();
    const std::size_t pixels = g.node_pixels(), stride = node_contrast_stride(g);
    const std::size_t per_node = (pixels + stride - 1) / stride;
    std::vector<Rgba8> out(per_node * std::size_t(g.ns) * std::size_t(g.nt));
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            const Rgba8* image = slab.node_image(i, k);
            Rgba8* dst = out.data() + (std::size_t(k) * g.ns + std::size_t(i)) * per_node;
            for (std::size_t n = 0, m = 0; n < pixels; n += stride, ++m) dst[m] = image[n];
        }
    return out;
}

double node_contrast_of_samples(const SlabGeometry& g, const std::vector<Rgba8>& samples) {
    const std::size_t stride = node_contrast_stride(g), per_node = (g.node_pixels() + stride - 1) / stride;
    return node_contrast_of(g, [&](int i, int k, std::size_t n) {
        return samples[(std::size_t(k) * g.ns + std::size_t(i)) * per_node + n / stride];
    });
}

double node_contrast(const Slab& slab) {
    return node_contrast_of(slab.geometry(), [&](int i, int k, std::size_t n) { return slab.node_image(i, k)[n]; });
}

std::uint64_t uv_curvature_squares(const Slab& slab) {
    return uv_curvature_squares_of(slab.geometry(),
                                   [&](int i, int k, std::size_t n) { return slab.node_image(i, k)[n]; });
}

double uv_curvature_of_squares(const SlabGeometry& g, std::uint64_t squares) {
    const std::size_t pixels = g.node_pixels(), stride = node_contrast_stride(g), nu = std::size_t(g.nu);
    std::uint64_t terms = 0; // per node, then times the nodes and the three channels
    for (std::size_t n = 0; n < pixels; n += stride) terms += (n % nu + 2 < nu) + (n + 2 * nu < pixels);
    terms *= 3 * std::uint64_t(g.ns) * std::uint64_t(g.nt);
    return terms ? std::sqrt(double(squares) / double(terms)) : 0.0;
}

SlabContrast slab_contrast(const Slab& slab) {
    return slab_contrast_of(slab.geometry(), [&](int i, int k, std::size_t n) { return slab.node_image(i, k)[n]; });
}

bool block_covered(const SwFrame& f, int x0, int x1, int y0, int y1) {
    if (f.rt.slabs.size() != 1 || f.slabs.size() != 1 || x0 >= x1 || y0 >= y1) return false;
    const SlabRaySetup& s = f.rt.slabs[0];
    const SwSlabSetup& w = f.slabs[0];
    if (!s.eye_can_see || w.width < 2 || w.height < 2 || !w.column_offset.empty()) return false;
    // Float's rounding, with room to spare: of a ray component (the sum of its three terms' sizes m) and of q = R.x /
    // R.z (err_q), then of the index a + b q.
    constexpr double eps = 8 * 0x1p-24;
    auto inside = [](double a, double b, double q, double err_q, double lo, double hi) {
        const double x = a + b * q, room = 1e-3 + 1e-5 * (std::abs(a) + std::abs(b * q)) + std::abs(b) * err_q;
        return x >= lo + room && x <= hi - room;
    };
    for (const int y : {y0, y1 - 1})
        for (const int x : {x0, x1 - 1}) {
            // film_ray's components: r0 + y dy + x dx.
            double r[3], m[3];
            for (int axis = 0; axis < 3; ++axis) {
                r[axis] = double(s.r0[axis]) + double(y) * s.dy[axis] + double(x) * s.dx[axis];
                m[axis] =
                    std::abs(double(s.r0[axis])) + std::abs(double(y) * s.dy[axis]) + std::abs(double(x) * s.dx[axis]);
            }
            if (!(r[2] < -1e3 * eps * m[2])) return false; // R.z < 0 however it rounds
            const double q = r[0] / r[2], p = r[1] / r[2];
            const double err_q = eps * (m[0] + std::abs(q) * m[2]) / std::abs(r[2]);
            const double err_p = eps * (m[1] + std::abs(p) * m[2]) / std::abs(r[2]);
            if (!inside(s.sigma_a, s.sigma_b, q, err_q, 0, s.ns - 1) ||
                !inside(s.tau_a, s.tau_b, p, err_p, 0, s.nt - 1) ||
                !inside(s.mu_a, s.mu_b, q, err_q, -0.5, s.nu - 0.5) ||
                !inside(s.nu_a, s.nu_b, p, err_p, -0.5, s.nv - 0.5))
                return false;
        }
    return true;
}

SwFrame make_sw_frame(const LightField& lf, const Camera& camera, Basis basis, std::uint32_t background, double scale,
                      const std::vector<SlabContrast>& contrasts, bool depth_corrected) {
    SwFrame f;
    f.rt = make_rt_frame(lf, camera, basis, background);
    if (depth_corrected) f.depth_maps = &lf;
    for (const Slab& slab : lf.slabs()) {
        const SlabGeometry& g = slab.geometry();
        const SlabContrast contrast = f.slabs.size() < contrasts.size() ? contrasts[f.slabs.size()] : SlabContrast{};
        const Camera c = slab_camera(g, camera);
        SwSlabSetup w;
        const Vec3 e = c.eye;
        const double d = g.st_z;
        if (!eye_can_see_slab(g, e)) {
            f.slabs.push_back(w);
            continue;
        }
        // The line from E through U on the UV plane meets the ST plane at S = E + f (U - E), f = (E.z - d) / E.z:
        // f in (0, 1) beyond the ST plane, 0 on it (every line crosses it at E), negative between the planes.
        const double fs = (e.z - d) / e.z;
        // The visible UV region; the corner pixel centres bound the frustum (the margin covers the rest).
        Rect r = visible_uv_region(g, c, 0.5);
        w.region = r;
        // An empty region still gets a minimal grid: a ray that float rounding lets in samples a sensible texel.
        auto point_if_empty = [](double& lo, double& hi, double min, double max) {
            if (lo <= hi) return;
            const double mid = 0.5 * (lo + hi);
            lo = hi = std::isfinite(mid) ? std::clamp(mid, min, max) : 0.5 * (min + max);
        };
        point_if_empty(r.x0, r.x1, g.uv.x0, g.uv.x1);
        point_if_empty(r.y0, r.y1, g.uv.y0, g.uv.y1);

        // Resolution: a whole number of texels per UV sample, from the ST step per UV sample and the node contrast,
        // times --sw-scale. See docs/architecture.md, "sw". The constant basis is cut at its cell boundaries
        // (below): without a lens one texel per UV sample is exact.
        const double texel_x = g.uv.width() / g.nu, texel_y = g.uv.height() / g.nv;
        const double st_scale_x = (g.ns - 1) / g.st.width(), st_scale_y = (g.nt - 1) / g.st.height();
        // Through a lens (camera.h) with a widened kernel (aperture > 1) the constant basis is not cut (its widened
        // box jumps at several nodes' edges in a cell); without one a piece is still one node's, each node looking
        // up its own UV point. A node image stretched across the grid (|lens_mu_b| > 1 of its samples per grid
        // sample) gets that many texels.
        const SlabRaySetup& rs = f.rt.slabs[f.slabs.size()];
        // Depth correction reconstructs each texel's own ray (no pieces: a texel's node lookups follow its depth).
        const bool pieced = basis == Basis::constant && (!rs.lens || rs.aperture_scale == 1) && !depth_corrected;
        int per_sample_x = pieced ? 1 : texels_per_sample(std::abs(fs) * texel_x * st_scale_x, contrast.nodes);
        int per_sample_y = pieced ? 1 : texels_per_sample(std::abs(fs) * texel_y * st_scale_y, contrast.nodes);
        // Lookups between the node images' samples: a focal plane off the UV plane moves each node's by its own
        // fraction of a sample (lens_mu_node). The warp's linear blend between two texels then misses the kink of the
        // bilinear UV reconstruction at a sample between them by up to the UV curvature times their distance in
        // samples (|lens_mu_b| / texels per sample) / 4: held to the same budget. (Depth correction moves each
        // texel's lookups too, but there the silhouettes dominate the error and its texels cost rt's rays: a finer
        // grid made sw three times slower than rt for 4-6 dB closer to it; docs/depth.md.)
        const auto off_samples = [&](float b, float node) {
            const bool off = rs.lens && (node != 0 || b != 1);
            return off ? texels_per_sample(std::max(1.0, std::abs(double(b))) / 4, contrast.uv_curvature) : 1;
        };
        per_sample_x = std::max(per_sample_x, off_samples(rs.lens_mu_b, rs.lens_mu_node));
        per_sample_y = std::max(per_sample_y, off_samples(rs.lens_nu_b, rs.lens_nu_node));
        if (rs.lens) {
            const auto stretch = [](float b) {
                return int(std::clamp(std::ceil(std::abs(double(b))), 1.0, sw_max_texels_per_sample));
            };
            per_sample_x = std::max(per_sample_x, stretch(rs.lens_mu_b));
            per_sample_y = std::max(per_sample_y, stretch(rs.lens_nu_b));
        }
        const double pitch_x = texel_x / per_sample_x / scale, pitch_y = texel_y / per_sample_y / scale;
        const Axis ax = lay_axis(r.x0, r.x1, pitch_x, fs, e.x, g.uv.x0, g.nu / g.uv.width(), g.st.x0, st_scale_x);
        const Axis ay = lay_axis(r.y0, r.y1, pitch_y, fs, e.y, g.uv.y0, g.nv / g.uv.height(), g.st.y0, st_scale_y);
        w.width = ax.count;
        w.height = ay.count;
        w.origin_x = ax.origin;
        w.origin_y = ay.origin;
        w.pitch_x = ax.pitch;
        w.pitch_y = ay.pitch;
        w.eye = e;
        w.sigma_a = float(ax.sigma_a);
        w.sigma_b = float(ax.sigma_b);
        w.mu_a = float(ax.mu_a);
        w.mu_b = float(ax.mu_b);
        w.tau_a = float(ay.sigma_a);
        w.tau_b = float(ay.sigma_b);
        w.nu_a = float(ay.mu_a);
        w.nu_b = float(ay.mu_b);
        // The ray's UV point is E - E.z (q, p): grid column (E.x - origin_x - E.z q) / pitch_x (in double, then rounded
        // once; both terms are of the grid's own size).
        w.gx_a = float((e.x - ax.origin) / ax.pitch);
        w.gx_b = float(-e.z / ax.pitch);
        w.gy_a = float((e.y - ay.origin) / ay.pitch);
        w.gy_b = float(-e.z / ay.pitch);
        if (pieced) {
            w.width = cut_pieces(ax, g.ns, w.column_sigma, w.column_mu, w.column_offset);
            w.height = cut_pieces(ay, g.nt, w.row_tau, w.row_nu, w.row_offset);
        } else {
            cut_rows_to_footprint(c, w);
        }
        f.slabs.push_back(w);
    }
    return f;
}

} // namespace lumigraph::detail
