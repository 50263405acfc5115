// SPDX-License-Identifier: MIT
// GLSL sources of the `gl` method, as C++ raw strings.
#include "lumigraph/render/gl/shaders.h"

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"

#include <fmt/format.h>

namespace lumigraph::detail {

const char* const gl_piece_vertex_shader = R"glsl(#version 450 core
layout(location = 0) in vec4 a_clip;
layout(location = 1) in ivec4 a_piece; // slab, node i, node k, unused
layout(location = 2) in ivec4 a_tile;  // tile tx, ty, stored origin x0, y0 (texels of the node image)
layout(location = 3) in vec4 a_ray;    // sigma, tau, mu, nu of the ray through the vertex (filtered path)
layout(location = 4) in vec2 a_lookup; // this node's UV lookup there (mu, nu; the lens moves it per node)
layout(location = 5) in vec2 a_texture; // the same as normalised coordinates of the piece's tile texture
flat out ivec4 v_piece;
flat out ivec4 v_tile;
out vec4 v_ray;
out vec2 v_lookup;
out vec2 v_texture;
void main() {
    gl_Position = a_clip;
    v_piece = a_piece;
    v_tile = a_tile;
    v_ray = a_ray;
    v_lookup = a_lookup;
    v_texture = a_texture;
}
)glsl";

namespace {
const char* const fragment_body = R"glsl(
// Specialised per program (llvmpipe runs every side of a branch on a uniform): the basis, one slab or several, the lens.
#if SINGLE_SLAB
const int u_slab_count = 1;
#else
uniform int u_slab_count;
#endif
const int u_basis = BASIS; // BASIS_CONSTANT, ...
uniform vec3 u_r0[MAX_SLABS];    // slab-space ray through pixel centre (0, 0)
uniform vec3 u_dx[MAX_SLABS];    // its step per pixel along x
uniform vec3 u_dy[MAX_SLABS];    // and along y
uniform vec4 u_st_map[MAX_SLABS]; // sigma = x + y q, tau = z + w p (q = R.x/R.z, p = R.y/R.z)
uniform vec4 u_uv_map[MAX_SLABS]; // mu = x + y q, nu = z + w p
uniform ivec4 u_grid[MAX_SLABS];  // ns, nt, nu, nv
uniform ivec4 u_tiles[MAX_SLABS]; // tile size along u and v, tile count along u and v
uniform int u_eye_sees[MAX_SLABS]; // the eye on the viewing side of the UV plane (slab_rule.h)
#if FILTERED
uniform sampler2D u_texels; // normalised RGBA8, GL_LINEAR, clamped to the edge (the image's edge or the tile border)
#else
uniform usampler2D u_texels;
#endif
// The camera's lens (slab_ray_setup.h): node (i, k) reads mu = x + y mu_ray + u_lens_node.x i, nu likewise.
const int u_lens = LENS;
uniform float u_aperture_scale;   // A of aperture_kernel.h
uniform vec4 u_lens_uv[MAX_SLABS];
uniform vec2 u_lens_node[MAX_SLABS];

flat in ivec4 v_piece;
flat in ivec4 v_tile;

// The pixel's ray in slab s, the same operations wherever it is needed, so that slab-rule ties break alike.
vec3 slab_ray(int s, vec2 pixel) {
    precise vec3 r = fma(vec3(pixel.x), u_dx[s], u_r0[s] + pixel.y * u_dy[s]);
    return r;
}

// Continuous indices (sigma, tau, mu, nu) of the pixel's ray in slab s; false if s does not cover it (slab_rule.h).
bool intersect(int s, vec2 pixel, out vec4 idx, out float score) {
    precise vec3 r = slab_ray(s, pixel);
    score = -r.z;
    idx = vec4(0.0);
    if (u_eye_sees[s] == 0 || !(r.z < 0.0)) return false;
    precise float inv = 1.0 / r.z;
    precise float q = r.x * inv, p = r.y * inv;
    precise vec4 m = vec4(fma(u_st_map[s].y, q, u_st_map[s].x), fma(u_st_map[s].w, p, u_st_map[s].z),
                          fma(u_uv_map[s].y, q, u_uv_map[s].x), fma(u_uv_map[s].w, p, u_uv_map[s].z));
    idx = m;
    ivec4 g = u_grid[s];
    return m.x >= 0.0 && m.x <= float(g.x - 1) && m.y >= 0.0 && m.y <= float(g.y - 1) && m.z >= -0.5 &&
           m.z <= float(g.z) - 0.5 && m.w >= -0.5 && m.w <= float(g.w) - 0.5;
}

void cell_of(float x, int n, out int cell, out float frac) {
    cell = min(int(floor(x)), n - 2);
    frac = min(x - float(cell), 1.0);
}

void cubic_weights(float f, out float w[4]) {
    float f2 = f * f, f3 = f2 * f, g = 1.0 - f;
    w[0] = g * g * g / 6.0;
    w[1] = (3.0 * f3 - 6.0 * f2 + 4.0) / 6.0;
    w[2] = (-3.0 * f3 + 3.0 * f2 + 3.0 * f + 1.0) / 6.0;
    w[3] = f3 / 6.0;
}

// Weight of node (i, k) at (sigma, tau): the sum of the st_weights entries that name it (border clamping folds the
// weights of nodes outside the grid onto the edge node).
float node_weight(float sigma, float tau, int ns, int nt, int i, int k) {
    if (u_basis == BASIS_CONSTANT) {
        int ci = min(int(floor(sigma + 0.5)), ns - 1), ck = min(int(floor(tau + 0.5)), nt - 1);
        return (ci == i && ck == k) ? 1.0 : 0.0;
    }
    int ci, ck;
    float fs, ft;
    cell_of(sigma, ns, ci, fs);
    cell_of(tau, nt, ck, ft);
    int di = i - ci, dk = k - ck;
    if (u_basis == BASIS_LINEAR) {
        float w = 0.0;
        if (fs >= ft) {
            if (di == 0 && dk == 0) w += 1.0 - fs;
            if (di == 1 && dk == 0) w += fs - ft;
        } else {
            if (di == 0 && dk == 0) w += 1.0 - ft;
            if (di == 0 && dk == 1) w += ft - fs;
        }
        if (di == 1 && dk == 1) w += min(fs, ft);
        return w;
    }
    if (u_basis == BASIS_BILINEAR) {
        float ws = di == 0 ? 1.0 - fs : di == 1 ? fs : 0.0;
        float wt = dk == 0 ? 1.0 - ft : dk == 1 ? ft : 0.0;
        return ws * wt;
    }
    float ws[4], wt[4];
    cubic_weights(fs, ws);
    cubic_weights(ft, wt);
    float w = 0.0;
    for (int b = 0; b < 4; ++b) {
        if (clamp(ck - 1 + b, 0, nt - 1) != k) continue;
        for (int a = 0; a < 4; ++a)
            if (clamp(ci - 1 + a, 0, ns - 1) == i) w += ws[a] * wt[b];
    }
    return w;
}

// aperture_kernel.h: basis_profile_1d and the linear basis's hat.
float profile_1d(float x) {
    float a = abs(x);
    if (u_basis == BASIS_CONSTANT) return x >= -0.5 && x < 0.5 ? 1.0 : 0.0;
    if (u_basis == BASIS_CUBIC) {
        if (a < 1.0) return (3.0 * a * a * a - 6.0 * a * a + 4.0) / 6.0;
        float g = max(2.0 - a, 0.0);
        return g * g * g / 6.0;
    }
    return max(1.0 - a, 0.0);
}

// The aperture's weight of node (i, k) (aperture_kernel.h): the widened profile over every lattice node, those outside
// the grid folded onto their clamped edge node, over its total. Separable bases one axis at a time.
float folded_1d(float x, int n, int node, float scale, float reach, out float total) {
    total = 0.0;
    float mine = 0.0;
    for (int j = int(floor(x - reach)); j <= int(ceil(x + reach)); ++j) {
        float p = profile_1d((x - float(j)) / scale);
        total += p;
        if (clamp(j, 0, n - 1) == node) mine += p;
    }
    return mine;
}

float lens_node_weight(float sigma, float tau, int ns, int nt, int i, int k) {
    float scale = u_aperture_scale;
    float reach = (u_basis == BASIS_CONSTANT ? 0.5 : u_basis == BASIS_CUBIC ? 2.0 : 1.0) * scale;
    if (u_basis != BASIS_LINEAR) {
        float ts, tt;
        float ws = folded_1d(sigma, ns, i, scale, reach, ts), wt = folded_1d(tau, nt, k, scale, reach, tt);
        return ts > 0.0 && tt > 0.0 ? (ws / ts) * (wt / tt) : 0.0;
    }
    float total = 0.0, mine = 0.0;
    for (int b = int(floor(tau - reach)); b <= int(ceil(tau + reach)); ++b)
        for (int a = int(floor(sigma - reach)); a <= int(ceil(sigma + reach)); ++a) {
            float x = (sigma - float(a)) / scale, y = (tau - float(b)) / scale;
            float p = max(x * y >= 0.0 ? 1.0 - max(abs(x), abs(y)) : 1.0 - abs(x) - abs(y), 0.0);
            total += p;
            if (clamp(a, 0, ns - 1) == i && clamp(b, 0, nt - 1) == k) mine += p;
        }
    return total > 0.0 ? mine / total : 0.0;
}

#if DEPTH
// The depth path (depth_corrected_reconstruction.cpp): the film's slab, ray and depth per pixel come from the CPU
// (render/cpu/depth_film.h); each node adds its term of surface_at, on the ray's surface and, where the vote about an
// edge was divided, on the front surface, as weight x colour and the weight (both x 255: the weights cut for
// occlusion to 1/64 keep their precision in the 2^-12 quanta). The whole node image is the tile (tiles = 1).
uniform sampler2D u_depths;     // this node's depth map (R32F, misses as MISS_DEPTH)
uniform sampler2D u_film_ray;   // sigma, tau, mu, nu of the pixel's ray
uniform sampler2D u_film_depth; // z, front_z, front_weight, slab (-1: none)
uniform vec4 u_st_step[MAX_SLABS];    // the node grid: x0, dx, y0, dy (slab space)
uniform vec4 u_uv_step[MAX_SLABS];    // the sample grid: x0, width / nu, y0, height / nv
uniform vec3 u_depth_rule[MAX_SLABS]; // st_z, the same-surface tolerance, the far limit (depth_rule::)
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_weight;
layout(location = 2) out vec4 o_front_color;
layout(location = 3) out float o_front_weight;

vec4 sample_at(ivec2 at) {
#if FILTERED
    return floor(texelFetch(u_texels, at, 0) * 255.0 + 0.5);
#else
    return vec4(texelFetch(u_texels, at, 0));
#endif
}

bool is_miss(float d) { return d < MISS_LIMIT; }

// This node's term of surface_at on the surface at depth z (far_limit and below: a miss): weight x colour and the
// weight, or nothing where the node has no sample of a miss.
void node_on_surface(int slab, vec4 ray, float z, float basis_weight, out vec4 sum, out float weight) {
    sum = vec4(0.0);
    weight = 0.0;
    vec4 st = u_st_step[slab], uv = u_uv_step[slab];
    vec3 rule = u_depth_rule[slab];
    float st_z = rule.x, edge = rule.y;
    bool far = z < rule.z;
    ivec4 g = u_grid[slab];
    // ray_in_slab, depth_point and node_lookup.
    float st_x = st.x + ray.x * st.y, st_y = st.z + ray.y * st.w;
    float uv_x = uv.x + (ray.z + 0.5) * uv.y, uv_y = uv.z + (ray.w + 0.5) * uv.w;
    float x = uv_x + z / st_z * (st_x - uv_x), y = uv_y + z / st_z * (st_y - uv_y);
    if (z != 0.0) {
        float k = st_z / (st_z - z);
        float nx = st.x + float(v_piece.y) * st.y, ny = st.z + float(v_piece.z) * st.w;
        x = nx + k * (x - nx);
        y = ny + k * (y - ny);
    }
    // bilinear_taps
    float mu = clamp((x - uv.x) / uv.y - 0.5, 0.0, float(g.z - 1));
    float nu = clamp((y - uv.z) / uv.w - 0.5, 0.0, float(g.w - 1));
    int j0 = int(mu), l0 = int(nu);
    int j1 = min(j0 + 1, g.z - 1), l1 = min(l0 + 1, g.w - 1);
    float fu = mu - float(j0), fv = nu - float(l0);
    float tw[4] = float[4]((1.0 - fu) * (1.0 - fv), fu * (1.0 - fv), (1.0 - fu) * fv, fu * fv);
    ivec2 at[4] = ivec2[4](ivec2(j0, l0), ivec2(j1, l0), ivec2(j0, l1), ivec2(j1, l1));
    // surface_colour: the samples on the surface (a miss: the misses), else all four, or (a miss) none.
    float d[4], w[4];
    float total = 0.0;
    for (int t = 0; t < 4; ++t) {
        d[t] = texelFetch(u_depths, at[t] - v_tile.zw, 0).r;
        w[t] = (is_miss(d[t]) ? far : abs(d[t] - z) <= edge) ? tw[t] : 0.0;
        total += w[t];
    }
    if (!(total > 0.0)) {
        if (far) return;
        w = tw;
        total = 1.0;
    }
    vec4 c = vec4(0.0);
    for (int t = 0; t < 4; ++t) c += (w[t] / total) * sample_at(at[t] - v_tile.zw);
    // depth_over_taps: occluded from this node where what it sees there lies clearly nearer to it.
    float known = 0.0, mean = 0.0, lo = 3.0e38, hi = -3.0e38, best_w = -1.0, nearest = 0.0;
    for (int t = 0; t < 4; ++t) {
        if (is_miss(d[t])) continue;
        mean += tw[t] * d[t];
        known += tw[t];
        lo = min(lo, d[t]);
        hi = max(hi, d[t]);
        if (tw[t] > best_w) {
            best_w = tw[t];
            nearest = d[t];
        }
    }
    bool occluded = false;
    if (!far && known > 0.0) occluded = (hi - lo > edge ? nearest : mean / known) > z + edge;
    weight = occluded ? basis_weight / OCCLUDED_DIVISOR : basis_weight;
    sum = weight * c;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 film = texelFetch(u_film_depth, pixel, 0);
    int slab = v_piece.x;
    if (int(film.w) != slab) discard; // another slab's pixel, or none's
    vec4 ray = texelFetch(u_film_ray, pixel, 0);
    ivec4 g = u_grid[slab];
    float w = node_weight(ray.x, ray.y, g.x, g.y, v_piece.y, v_piece.z);
    if (!(w > 0.0)) discard;
    vec4 sum, front = vec4(0.0);
    float weight, front_weight = 0.0;
    node_on_surface(slab, ray, film.x, w, sum, weight);
    if (film.z > 0.0) node_on_surface(slab, ray, film.y, w, front, front_weight);
    o_color = floor(sum * QUANTA + 0.5) / QUANTA;
    o_weight = floor(weight * 255.0 * QUANTA + 0.5) / QUANTA;
    o_front_color = floor(front * QUANTA + 0.5) / QUANTA;
    o_front_weight = floor(front_weight * 255.0 * QUANTA + 0.5) / QUANTA;
}
#elif !FILTERED
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_weight;

void main() {
    vec2 pixel = gl_FragCoord.xy - vec2(0.5); // integer pixel coordinates, as rt's x and y
    int slab = v_piece.x;

    // The slab rule: the covering slab facing the ray most squarely, ties to the lower index.
    int best = -1;
    float best_score = 0.0;
    vec4 idx = vec4(0.0);
    for (int s = 0; s < u_slab_count; ++s) {
        vec4 m;
        float score;
        if (intersect(s, pixel, m, score) && (best < 0 || score > best_score)) {
            best = s;
            best_score = score;
            if (s == slab) idx = m;
        }
    }
    if (best != slab) discard;

    ivec4 g = u_grid[slab];
    float w;
    if (u_lens != 0) {
        w = lens_node_weight(idx.x, idx.y, g.x, g.y, v_piece.y, v_piece.z);
        // This node's own UV lookup, with rt's operations (lens_sums-inl.h).
        vec4 lm = u_lens_uv[slab];
        precise float mu_node = fma(lm.y, idx.z, lm.x) + u_lens_node[slab].x * float(v_piece.y);
        precise float nu_node = fma(lm.w, idx.w, lm.z) + u_lens_node[slab].y * float(v_piece.z);
        idx.z = mu_node;
        idx.w = nu_node;
    } else {
        w = node_weight(idx.x, idx.y, g.x, g.y, v_piece.y, v_piece.z);
    }
    if (!(w > 0.0)) discard;

    // UV: bilinear, clamped to the edge, exactly as rt; the tile owning the footprint's lower-left texel draws it.
    float mu = clamp(idx.z, 0.0, float(g.z - 1)), nu = clamp(idx.w, 0.0, float(g.w - 1));
    int j0 = min(int(floor(mu)), max(g.z - 2, 0)), l0 = min(int(floor(nu)), max(g.w - 2, 0));
    ivec4 t = u_tiles[slab];
    if (min(j0 / t.x, t.z - 1) != v_tile.x || min(l0 / t.y, t.w - 1) != v_tile.y) discard;
    float fu = mu - float(j0), fv = nu - float(l0);
    ivec2 at = ivec2(j0, l0) - v_tile.zw;
    ivec2 su = ivec2(g.z > 1 ? 1 : 0, 0), sv = ivec2(0, g.w > 1 ? 1 : 0);
    vec4 c00 = vec4(texelFetch(u_texels, at, 0)), c10 = vec4(texelFetch(u_texels, at + su, 0));
    vec4 c01 = vec4(texelFetch(u_texels, at + sv, 0)), c11 = vec4(texelFetch(u_texels, at + su + sv, 0));
    float gu = 1.0 - fu, gv = 1.0 - fv;
    vec4 c = (w * (gu * gv)) * c00 + (w * (fu * gv)) * c10 + (w * (gu * fv)) * c01 + (w * (fu * fv)) * c11;

    // Multiples of 2^-12 below 2^12 add exactly in float: the sum is the same in any draw, tile or pipe order.
    o_color = floor(c * QUANTA + 0.5) / QUANTA;
    o_weight = floor(w * QUANTA + 0.5) / QUANTA;
}
#else
in vec4 v_ray;
in vec2 v_lookup;

in vec2 v_texture;
layout(location = 0) out vec4 o_color;
#if !WEIGHT_IN_ALPHA
layout(location = 1) out float o_weight;
#endif

void main() {
    // sigma, tau, mu, nu are affine across the piece (it lies in the ST or the UV plane): interpolated, not recomputed.
    int slab = v_piece.x;
    ivec4 g = u_grid[slab];
    vec4 idx = v_ray;
    if (u_eye_sees[slab] == 0 || !(idx.z >= -0.5 && idx.z <= float(g.z) - 0.5 && idx.w >= -0.5 &&
                                     idx.w <= float(g.w) - 0.5))
        discard;
    if (u_slab_count > 1) {
        // The slab rule against the other slabs, their rays as the exact path computes them.
        vec2 pixel = gl_FragCoord.xy - vec2(0.5);
        float score = -slab_ray(slab, pixel).z;
        for (int s = 0; s < u_slab_count; ++s) {
            vec4 m;
            float other;
            if (s != slab && intersect(s, pixel, m, other) && (other > score || (other == score && s < slab))) discard;
        }
    }
    float w;
    if (u_lens != 0)
        w = lens_node_weight(idx.x, idx.y, g.x, g.y, v_piece.y, v_piece.z);
    else if (u_basis == BASIS_BILINEAR)
        w = max(1.0 - abs(idx.x - float(v_piece.y)), 0.0) * max(1.0 - abs(idx.y - float(v_piece.z)), 0.0);
    else
        w = node_weight(idx.x, idx.y, g.x, g.y, v_piece.y, v_piece.z);
    if (!(w > 0.0)) discard;

    // Clamping to the edge texel equals clamping (mu, nu) to the image: only the tile test needs them clamped.
    ivec4 t = u_tiles[slab];
    if (t.z * t.w > 1) {
        float mu = clamp(v_lookup.x, 0.0, float(g.z - 1)), nu = clamp(v_lookup.y, 0.0, float(g.w - 1));
        int j0 = min(int(floor(mu)), max(g.z - 2, 0)), l0 = min(int(floor(nu)), max(g.w - 2, 0));
        if (min(j0 / t.x, t.z - 1) != v_tile.x || min(l0 / t.y, t.w - 1) != v_tile.y) discard;
    }
    vec4 c = (w * 255.0) * texture(u_texels, v_texture);
    o_color = floor(c * QUANTA + 0.5) / QUANTA;
#if WEIGHT_IN_ALPHA
    o_color.a = floor(w * QUANTA + 0.5) / QUANTA; // every sample is opaque: alpha is 255 times the weight
#else
    o_weight = floor(w * QUANTA + 0.5) / QUANTA;
#endif
}
#endif
)glsl";

} // namespace

std::string gl_piece_fragment_shader(const FragmentVariant& v) {
    return fmt::format("#version 450 core\n#define FILTERED {}\n#define WEIGHT_IN_ALPHA {}\n#define BASIS {}\n"
                       "#define SINGLE_SLAB {}\n#define LENS {}\n#define DEPTH {}\nconst int MAX_SLABS = {};\n"
                       "const int BASIS_CONSTANT = {}, BASIS_LINEAR = {}, BASIS_BILINEAR = {}, BASIS_CUBIC = {};\n"
                       "const float QUANTA = {:.1f};\nconst float MISS_DEPTH = {:e}, MISS_LIMIT = {:e};\n"
                       "const float OCCLUDED_DIVISOR = {:.1f};\n",
                       int(v.filtered), int(v.weight_in_alpha), int(v.basis), v.single_slab ? 1 : 0, int(v.lens),
                       int(v.depth), max_slabs, int(Basis::constant), int(Basis::linear), int(Basis::bilinear),
                       int(Basis::cubic), gl_partial_quanta, gl_miss_depth, gl_miss_limit,
                       depth_rule::occluded_weight_divisor) +
           fragment_body;
}

} // namespace lumigraph::detail
