// SPDX-License-Identifier: MIT
// rt's vectors on a film whose pixels share sigma and mu down each column as they share tau and nu along each row (a
// film parallel to the slab planes, unrolled: the paper's benchmark view, and every eye moved parallel to the slab
// without turning). A vector's ST axis along s, its UV columns and weights and its window's columns are then the same
// in every film row: a block finds them once per column of vectors (FilmColumn), and each row adds its t and v parts
// (FilmRow) and the node sums. The very operations of intersect, bilinear_taps and add_nodes_windowed, so the same
// bits. Highway per-target header: include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_FILM_COLUMNS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_FILM_COLUMNS_INL_H_
#undef LUMIGRAPH_RENDER_CPU_FILM_COLUMNS_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_FILM_COLUMNS_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/render/cpu/basis_lanes-inl.h"
#include "lumigraph/render/cpu/node_sums-inl.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Whether a one-slab frame's film is parallel to its planes and unrolled: R.z is the same for every pixel, R.x
/// depends on the column only and R.y on the row only.
inline bool film_parallel_unrolled(const SlabRaySetup& s) {
    return s.eye_can_see && !s.lens && s.dx[1] == 0.0f && s.dx[2] == 0.0f && s.dy[0] == 0.0f && s.dy[2] == 0.0f;
}

/// The column part of a vector of film pixels x .. x + Lanes - 1 (film_parallel_unrolled) and, where the lanes fit
/// add_nodes_windowed's window as far as their columns tell, what it needs of them.
template <Basis B, class DF> struct FilmColumn {
    using DU = hn::RebindToUnsigned<DF>;
    static constexpr int most = StAxis<B, DF>::taps + 2; // (add_nodes_windowed's bound)

    hn::Mask<DF> covered;      ///< the lanes the slab covers along s (all of them, in a row it covers along t)
    bool any = false;          ///< some lane is covered
    bool fits = false;         ///< the window holds the lanes' columns and ST nodes
    bool narrow = false;       ///< UvWindow::narrow
    LaneRange nodes;           ///< the lanes' ST nodes along s
    std::int32_t j_lo = 0;     ///< the window's first UV column
    hn::Vec<hn::RebindToSigned<DF>> idx0; ///< each lane's column j0 in the window
    LinearTaps<DF> u;                     ///< the lanes' UV columns
    hn::Vec<DU> weights[most];            ///< sa.weight_of(nodes.lo ..  nodes.hi)

    FilmColumn() = default;
    FilmColumn(DF df, const SlabRaySetup& s, int x) : covered(hn::FirstN(df, 0)) {
        const hn::RebindToSigned<DF> di;
        // intersect's operations along s (every row's: R.x and R.z do not depend on it).
        const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
        const auto inv = hn::Div(hn::Set(df, 1.0f), film_ray(df, s, xf, 0.0f, 2));
        const auto q = hn::Mul(film_ray(df, s, xf, 0.0f, 0), inv);
        auto sigma = hn::MulAdd(hn::Set(df, s.sigma_b), q, hn::Set(df, s.sigma_a));
        auto mu = hn::MulAdd(hn::Set(df, s.mu_b), q, hn::Set(df, s.mu_a));
        covered = covers_along_s(df, s, sigma, mu);
        const auto first = hn::FindFirstTrue(df, covered);
        if (first < 0) return;
        any = true;
        sigma = hn::IfThenElseZero(covered, sigma);
        mu = hn::IfThenElseZero(covered, mu);
        u = linear_taps(df, mu, s.nu);
        const StAxis<B, DF> sa(df, sigma, s.ns);
        // find_uv_window's and add_nodes_windowed's conditions on the columns.
        const std::size_t f = std::size_t(first), last = f + hn::CountTrue(df, covered) - 1;
        const auto act = hn::RebindMask(di, covered);
        const LaneRange js = end_lanes_range(di, u.lower, f, last);
        nodes = {end_lanes_range(di, sa.lowest(), f, last).lo, end_lanes_range(di, sa.highest(), f, last).hi};
        fits = js.hi + (s.nu > 1 ? 1 : 0) - js.lo < std::int32_t(2 * hn::Lanes(df)) &&
               all_within(di, act, u.lower, js) && nodes.hi - nodes.lo < most && nodes.lo >= 0 &&
               all_within(di, act, sa.lowest(), nodes) && all_within(di, act, sa.highest(), nodes);
        if (!fits) return;
        j_lo = js.lo;
        narrow = hn::MaxLanes(df) <= 8 && js.hi - js.lo < std::int32_t(hn::Lanes(df));
        idx0 = hn::Sub(u.lower, hn::Set(di, js.lo));
        for (int i = nodes.lo; i <= nodes.hi; ++i) weights[i - nodes.lo] = sa.weight_of(i);
    }
};

/// The row part of film row y's vectors (film_parallel_unrolled): whether the slab covers the row along t, its UV
/// row and weights.
template <class DF> struct FilmRow {
    bool covered = false;
    std::int32_t l0 = 0;
    LinearTaps<DF> v;

    FilmRow() = default;
    FilmRow(DF df, const SlabRaySetup& s, float y) {
        // intersect's operations along t (every column's: R.y and R.z do not depend on it).
        const auto x = hn::Zero(df);
        const auto rz = film_ray(df, s, x, y, 2);
        const auto p = hn::Mul(film_ray(df, s, x, y, 1), hn::Div(hn::Set(df, 1.0f), rz));
        const auto tau = hn::MulAdd(hn::Set(df, s.tau_b), p, hn::Set(df, s.tau_a));
        const auto nu = hn::MulAdd(hn::Set(df, s.nu_b), p, hn::Set(df, s.nu_a));
        covered = hn::AllTrue(df, covers_along_t(df, s, rz, tau, nu));
        v = linear_taps(df, nu, s.nv);
        l0 = hn::GetLane(v.lower);
    }
};

/// add_nodes_windowed for the covered lanes of column c in row r (its t axis `rows_t`): the same decision and the same
/// sums. False (nothing added) where they do not fit the window.
template <Basis B, class DF>
HWY_INLINE bool add_film_nodes(DF df, const SlabRaySetup& s, const FilmColumn<B, DF>& c, const FilmRow<DF>& r,
                               const UniformRows<B, DF>& rows_t, RgbaQ15<DF>& acc) {
    const LaneRange rows = rows_t.nodes;
    if (!c.fits || rows.hi - rows.lo >= FilmColumn<B, DF>::most || rows.lo < 0) return false;
    const std::int32_t su = s.nu > 1 ? 1 : 0, sv = s.nv > 1 ? s.nu : 0;
    const std::int32_t offset = r.l0 * s.nu + c.j_lo;
    const std::int64_t last_texel =
        (std::int64_t(rows.hi) * s.ns + c.nodes.hi) * s.node_texels + offset + sv + 2 * std::int64_t(hn::Lanes(df));
    if (last_texel > std::int64_t(s.ns) * s.nt * s.node_texels) return false;
    const auto w00 = q15_mul(c.u.g, r.v.g), w10 = q15_mul(c.u.f, r.v.g);
    const auto w01 = q15_mul(c.u.g, r.v.f), w11 = q15_mul(c.u.f, r.v.f);
    auto add_all = [&](auto narrow) {
        for (int k = rows.lo; k <= rows.hi; ++k) {
            const auto wt = rows_t.weight(k);
            for (int i = c.nodes.lo; i <= c.nodes.hi; ++i) {
                if (s.owned && !s.owned[std::size_t(k) * std::size_t(s.ns) + std::size_t(i)]) continue;
                const std::uint32_t* row0 = s.texels + node_texel_offset(s, i, k) + std::size_t(offset);
                const auto wn = q15_mul(c.weights[i - c.nodes.lo], wt);
                add_quad_windowed<decltype(narrow)::value>(df, row0, su, sv, c.idx0, q15_mul(wn, w00),
                                                           q15_mul(wn, w10), q15_mul(wn, w01), q15_mul(wn, w11), acc);
            }
        }
    };
    if constexpr (hn::MaxLanes(df) <= 8) {
        if (c.narrow) {
            add_all(std::true_type());
            return true;
        }
    }
    add_all(std::false_type());
    return true;
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
