// SPDX-License-Identifier: MIT
#include "lumigraph/render/decoded/frame_bands.h"

#include "lumigraph/render/tiled/tile_pieces.h"

#include <algorithm>
#include <cmath>

namespace lumigraph {
namespace {

/// Float rounding allowance of a continuous index, in index units: the kernels compute theirs in float.
constexpr double index_slack = 1e-3;

/// Marks the nodes [0, n) that a basis of `basis` weights at continuous node index x (edge nodes replicated).
void mark_nodes(double x, int n, Basis basis, std::vector<std::uint8_t>& marked) {
    const int reach = basis == Basis::cubic ? 1 : 0;
    const int lo = int(std::floor(x - index_slack)) - reach, hi = int(std::floor(x + index_slack)) + 1 + reach;
    for (int m = lo; m <= hi; ++m) marked[std::size_t(std::clamp(m, 0, n - 1))] = 1;
}

/// The UV rows [lo, hi] the bilinear footprint at continuous sample index y reads (clamped as the kernels clamp).
void footprint_rows(double y, int n, int& lo, int& hi) {
    lo = std::clamp(int(std::floor(y - index_slack)), 0, n - 1);
    hi = std::clamp(int(std::floor(y + index_slack)) + 1, 0, n - 1);
}

void add_all_bands(const SlabGeometry& g, const TileLayout& layout, int slab, std::vector<std::size_t>& out) {
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            for (int ty = 0; ty < layout.v_grid(slab).count; ++ty) out.push_back(layout.tile_id(slab, i, k, 0, ty));
}

} // namespace

std::vector<std::size_t> rt_frame_bands(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                        const Camera& camera, Basis basis) {
    std::vector<std::size_t> out;
    for (const TilePiece& p : visible_tile_pieces(slabs, layout, camera, basis, {}, -1)) {
        out.push_back(p.tile);
        // The tile's border row is the next band's first.
        if (p.ty + 1 < layout.v_grid(p.slab).count) out.push_back(p.tile + 1);
    }
    return out;
}

std::vector<std::size_t> sw_frame_bands(const detail::SwFrame& frame, const std::vector<SlabGeometry>& slabs,
                                        const TileLayout& layout, Basis basis) {
    std::vector<std::size_t> out;
    for (int s = 0; s < int(slabs.size()); ++s) {
        const detail::SwSlabSetup& w = frame.slabs[std::size_t(s)];
        if (w.width <= 0 || w.height <= 0) continue;
        const SlabGeometry& g = slabs[std::size_t(s)];
        if (frame.rt.slabs[std::size_t(s)].lens) {
            // Through a lens every node reads its own UV rows (over a widened kernel where the aperture is): take
            // the whole slab.
            add_all_bands(g, layout, s, out);
            continue;
        }
        const TileGrid& vg = layout.v_grid(s);
        const bool pieces = !w.column_sigma.empty(); // make_sw_frame's pieces of the constant basis
        // Node columns: every stored texel column's sigma (the UV columns are whole rows of a band).
        std::vector<std::uint8_t> columns(std::size_t(g.ns), 0);
        for (int c = 0; c < w.width; ++c)
            mark_nodes(pieces ? w.column_sigma[std::size_t(c)] : double(w.sigma_a) + double(w.sigma_b) * c, g.ns, basis,
                       columns);
        // Per node row, the bands its texel rows read.
        std::vector<std::uint8_t> rows(std::size_t(g.nt) * vg.count, 0), nodes(std::size_t(g.nt));
        for (int r = 0; r < w.height; ++r) {
            const double tau = pieces ? w.row_tau[std::size_t(r)] : double(w.tau_a) + double(w.tau_b) * r;
            const double nu = pieces ? w.row_nu[std::size_t(r)] : double(w.nu_a) + double(w.nu_b) * r;
            std::fill(nodes.begin(), nodes.end(), 0);
            mark_nodes(tau, g.nt, basis, nodes);
            int lo, hi;
            footprint_rows(nu, g.nv, lo, hi);
            for (int k = 0; k < g.nt; ++k)
                if (nodes[std::size_t(k)])
                    for (int b = vg.tile_of(lo); b <= vg.tile_of(hi); ++b) rows[std::size_t(k) * vg.count + b] = 1;
        }
        for (int k = 0; k < g.nt; ++k)
            for (int b = 0; b < vg.count; ++b)
                if (rows[std::size_t(k) * vg.count + b])
                    for (int i = 0; i < g.ns; ++i)
                        if (columns[std::size_t(i)]) out.push_back(layout.tile_id(s, i, k, 0, b));
    }
    return out;
}

std::vector<std::size_t> whole_node_bands(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                          const std::vector<std::size_t>& bands) {
    std::vector<std::vector<std::uint8_t>> nodes(slabs.size());
    for (std::size_t s = 0; s < slabs.size(); ++s) nodes[s].assign(std::size_t(slabs[s].ns) * slabs[s].nt, 0);
    for (const std::size_t b : bands) {
        if (b >= layout.tile_count()) continue;
        const TileAddress a = layout.locate(b);
        nodes[std::size_t(a.slab)][std::size_t(a.k) * slabs[std::size_t(a.slab)].ns + a.i] = 1;
    }
    std::vector<std::size_t> out;
    for (int s = 0; s < int(slabs.size()); ++s) {
        const SlabGeometry& g = slabs[std::size_t(s)];
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i)
                if (nodes[std::size_t(s)][std::size_t(k) * g.ns + i])
                    for (int ty = 0; ty < layout.v_grid(s).count; ++ty) out.push_back(layout.tile_id(s, i, k, 0, ty));
    }
    return out;
}

} // namespace lumigraph
