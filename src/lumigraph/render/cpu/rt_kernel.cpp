// SPDX-License-Identifier: MIT
// The image-order reconstruction kernel: one loop body over SIMD lanes of a scanline, compiled for every Highway
// target and dispatched once at run time; the one-lane instance of the same body handles the row's tail.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/rt_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "lumigraph/render/cpu/column_taps-inl.h"
#include "lumigraph/render/cpu/lens_sums-inl.h"
#include "lumigraph/render/cpu/node_sums-inl.h"
#include "lumigraph/render/cpu/row_vectors-inl.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/simd_limit.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// UV rows a row of lanes climbs from which a flat film renders by patches (patch_tile_rows): below, most rows of
/// lanes fit a row's window, which costs fewer loads than a tile; above, more and more of them gather (a roll of 3
/// degrees at 512^2 over 256^2 node images climbs 0.42 rows: 2.98 -> 2.53 ms a frame by patches, 1 thread).
constexpr double patch_climb = 0.25;

/// The lanes `active` of slab `s`: through the camera's lens where it has one, else the plain basis (its t axis
/// from `rows` where the row has one for every lane, else from each lane's tau).
template <Basis B, class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> shade_lanes(DF df, const SlabRaySetup& s, const SlabLanes<DF>& l,
                                                         hn::Mask<DF> active, WindowUse& windows,
                                                         const std::common_type_t<UniformRows<B, DF>>* rows) {
    if (s.lens) return reconstruct_lens_lanes<B>(df, s, l.sigma, l.tau, l.mu, l.nu, active);
    if (rows) return reconstruct_sums<B>(df, s, l, active, windows, *rows).pack();
    return reconstruct_sums<B>(df, s, l, active, windows).pack();
}

/// Whether every pixel of a film row has the same tau (and nu): one slab, no lens, the film's rows parallel to the
/// slab's s axis (an unrolled view whose film is parallel to the slab planes, or tilted only about its rows). Then
/// the row's t axis is found once (UniformRows) instead of in every vector.
inline bool rows_share_tau(const RtFrame& f) {
    if (f.slabs.size() != 1) return false;
    const SlabRaySetup& s = f.slabs[0];
    return s.eye_can_see && !s.lens && s.dx[1] == 0.0f && s.dx[2] == 0.0f;
}

/// The tau of every pixel of film row y where rows_share_tau: intersect's very operations, on lanes that all hold it.
template <class DF> HWY_INLINE float row_tau(DF df, const SlabRaySetup& s, float y) {
    const auto x = hn::Zero(df);
    const auto inv = hn::Div(hn::Set(df, 1.0f), film_ray(df, s, x, y, 2));
    const auto p = hn::Mul(film_ray(df, s, x, y, 1), inv);
    const float tau = hn::GetLane(hn::MulAdd(hn::Set(df, s.tau_b), p, hn::Set(df, s.tau_a)));
    // A covered row's tau lies on the grid (covers_along_t); any other row's (NaN, huge) is clamped onto it, unused.
    return tau >= 0.0f ? std::min(tau, float(s.nt - 1)) : 0.0f;
}

/// Whether the film is also parallel to the slab planes and unrolled: R.z is the same for every pixel and R.x depends
/// on the column only, so the pixels of a film column share sigma and mu too (column_taps-inl.h).
inline bool film_parallel_unrolled(const RtFrame& f) {
    return rows_share_tau(f) && f.slabs[0].dy[0] == 0.0f && f.slabs[0].dy[2] == 0.0f;
}

/// The ColumnTaps of film pixels x .. x + Lanes - 1 where film_parallel_unrolled: intersect's operations along s, the
/// same in every row.
template <Basis B, class DF> HWY_INLINE ColumnTaps<B, DF> film_column(DF df, const SlabRaySetup& s, int x) {
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const auto inv = hn::Div(hn::Set(df, 1.0f), film_ray(df, s, xf, 0.0f, 2));
    const auto q = hn::Mul(film_ray(df, s, xf, 0.0f, 0), inv);
    const auto sigma = hn::MulAdd(hn::Set(df, s.sigma_b), q, hn::Set(df, s.sigma_a));
    const auto mu = hn::MulAdd(hn::Set(df, s.mu_b), q, hn::Set(df, s.mu_a));
    const auto covered = covers_along_s(df, s, sigma, mu);
    return {df, s, hn::IfThenElseZero(covered, sigma), hn::IfThenElseZero(covered, mu), covered, false};
}

/// The RowTaps of film row y there: intersect's operations along t, the same in every column.
template <class DF> HWY_INLINE RowTaps<DF> film_row(DF df, const SlabRaySetup& s, float y) {
    const auto x = hn::Zero(df);
    const auto rz = film_ray(df, s, x, y, 2);
    const auto p = hn::Mul(film_ray(df, s, x, y, 1), hn::Div(hn::Set(df, 1.0f), rz));
    const auto tau = hn::MulAdd(hn::Set(df, s.tau_b), p, hn::Set(df, s.tau_a));
    const auto nu = hn::MulAdd(hn::Set(df, s.nu_b), p, hn::Set(df, s.nu_a));
    return {df, s, nu, hn::AllTrue(df, covers_along_t(df, s, rz, tau, nu))};
}

/// Fixed-point sums of a vector of pixels and which lanes some slab covers.
template <class DF> struct LaneSums {
    RgbaQ15<DF> sums;
    hn::Mask<DF> covered;
};

/// Pixels x .. x + Lanes(df) - 1 of row y as sums over the nodes of every slab (zero where no slab covers a lane);
/// the plain bases only (no lens: RtRenderer::render_sums refuses one).
template <Basis B, class DF>
HWY_INLINE LaneSums<DF> sum_lanes(DF df, const RtFrame& f, int x, int y, WindowUse& windows) {
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const float yf = float(y);
    LaneSums<DF> out{RgbaQ15<DF>(df), hn::FirstN(df, 0)};
    if (f.slabs.size() == 1) {
        const SlabRaySetup& s = f.slabs[0];
        if (s.eye_can_see) {
            const auto l =
                intersect(df, s, film_ray(df, s, xf, yf, 0), film_ray(df, s, xf, yf, 1), film_ray(df, s, xf, yf, 2));
            if (!hn::AllFalse(df, l.covered)) out = {reconstruct_sums<B>(df, s, l, l.covered, windows), l.covered};
        }
        return out;
    }
    // Several slabs: the slab rule picks each lane's slab; then each chosen slab shades its own lanes.
    using DU = hn::RebindToUnsigned<DF>;
    SlabLanes<DF> lanes[max_slabs];
    hn::Mask<DF> chosen[max_slabs];
    choose_slabs(
        df, f.slabs, xf, yf, [](std::size_t) { return true; }, lanes, chosen);
    for (std::size_t i = 0; i < f.slabs.size(); ++i) {
        if (hn::AllFalse(df, chosen[i])) continue;
        const RgbaQ15<DF> acc = reconstruct_sums<B>(df, f.slabs[i], lanes[i], chosen[i], windows);
        const auto m = hn::RebindMask(DU(), chosen[i]);
        out.sums.rb = hn::IfThenElse(m, acc.rb, out.sums.rb);
        out.sums.ga = hn::IfThenElse(m, acc.ga, out.sums.ga);
        out.covered = hn::Or(out.covered, chosen[i]);
    }
    return out;
}

/// Pixels x .. x + Lanes(df) - 1 of row y; returns how many of those before x_end some slab covers.
template <Basis B, class DF>
HWY_INLINE std::int64_t render_lanes(DF df, const RtFrame& f, int x, int x_end, int y, std::uint32_t* out,
                                     WindowUse& windows, const std::common_type_t<UniformRows<B, DF>>* rows) {
    using DU = hn::RebindToUnsigned<DF>;
    const DU du;
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const float yf = float(y);
    auto result = hn::Set(du, f.background);
    const auto in_row = hn::FirstN(df, std::size_t(x_end - x));
    if (f.slabs.size() == 1) {
        const SlabRaySetup& s = f.slabs[0];
        std::int64_t covered = 0;
        if (s.eye_can_see) {
            const auto l =
                intersect(df, s, film_ray(df, s, xf, yf, 0), film_ray(df, s, xf, yf, 1), film_ray(df, s, xf, yf, 2));
            if (!hn::AllFalse(df, l.covered)) {
                result = hn::IfThenElse(hn::RebindMask(du, l.covered),
                                        shade_lanes<B>(df, s, l, l.covered, windows, rows), result);
                covered = std::int64_t(hn::CountTrue(df, hn::And(l.covered, in_row)));
            }
        }
        hn::StoreU(result, du, out);
        return covered;
    }
    // Several slabs: the slab rule picks each lane's slab; then each chosen slab shades its own lanes.
    SlabLanes<DF> lanes[max_slabs];
    hn::Mask<DF> chosen[max_slabs];
    choose_slabs(
        df, f.slabs, xf, yf, [](std::size_t) { return true; }, lanes, chosen);
    std::int64_t covered = 0;
    for (std::size_t i = 0; i < f.slabs.size(); ++i) {
        if (hn::AllFalse(df, chosen[i])) continue;
        result = hn::IfThenElse(hn::RebindMask(du, chosen[i]),
                                shade_lanes<B>(df, f.slabs[i], lanes[i], chosen[i], windows, nullptr), result);
        covered += std::int64_t(hn::CountTrue(df, hn::And(chosen[i], in_row)));
    }
    hn::StoreU(result, du, out);
    return covered;
}

/// The lanes of a patch (slab_lanes-inl.h: patch_columns; xf their columns, row their rays' row terms) as sums over
/// the nodes of the frame's one slab, and which lanes it covers (render_lanes' rays, so its bits).
template <Basis B, class DF>
HWY_INLINE LaneSums<DF> patch_lanes(DF df, const SlabRaySetup& s, hn::Vec<DF> xf, const hn::Vec<DF> (&row)[3],
                                    WindowUse& windows) {
    auto ray = [&](int a) { return hn::MulAdd(xf, hn::Set(df, s.dx[a]), row[a]); };
    const SlabLanes<DF> l = intersect(df, s, ray(0), ray(1), ray(2));
    LaneSums<DF> out{RgbaQ15<DF>(df), l.covered};
    if (!hn::AllFalse(df, l.covered)) out.sums = reconstruct_sums<B>(df, s, l, l.covered, windows);
    return out;
}

/// Where a frame renders by patches, the rows of the UV tiles that hold a patch's footprint (4 or 8,
/// patch_tile_rows_for), else 0: one slab without a lens, a film parallel to the slab planes, rolled enough that a
/// row of lanes climbs across UV rows (unrolled, a row's window holds it); a separable basis (the linear one gathers
/// anyway).
template <Basis B, class DF> int patch_tile_rows(DF df, const RtFrame& f) {
    if (B == Basis::linear || !f.texel_windows || f.slabs.size() != 1) return 0;
    const SlabRaySetup& s = f.slabs[0];
    if (!s.eye_can_see || s.lens || s.dx[2] != 0.0f || s.dy[2] != 0.0f || s.r0[2] == 0.0f) return 0;
    const double inv = 1.0 / double(s.r0[2]);
    if (std::abs(double(s.nu_b) * s.dx[1] * inv) * double(hn::Lanes(df)) < patch_climb) return 0;
    return patch_tile_rows_for(df, s, inv, s.mu_b, s.nu_b);
}

/// Walks block [x0, x1) x [y0, y1): by patches where the frame renders by them (patch(xf, row, x, y) for the patch
/// from pixel (x, y), windows.tile_rows set meanwhile), and by rows elsewhere (rows(y, xa, xb): pixels xa .. xb - 1
/// of row y; returns its vectors): the columns right of the patches and the rows below them. render and the sums
/// of distributed rendering take the same paths, so the same bits. Returns the vectors run.
template <Basis B, class Patch, class Rows>
HWY_INLINE std::int64_t walk_block(const RtFrame& f, int x0, int x1, int y0, int y1, WindowUse& windows, Patch patch,
                                   Rows rows) {
    const hn::ScalableTag<float> df;
    std::int64_t vectors = 0;
    int patch_y1 = y0; // rows rendered by patches, whose columns up to patch_x1
    if constexpr (hn::MaxLanes(df) >= 8) {
        constexpr int r = patch_rows(df) > 0 ? patch_rows(df) : 1; // (checked, not run, for the narrow targets)
        windows.tile_rows = patch_tile_rows<B>(df, f);
        if (windows.tile_rows > 0 && x1 - x0 >= 4 && y1 - y0 >= r) {
            const int patch_x1 = x0 + (x1 - x0) / 4 * 4;
            patch_y1 = y0 + (y1 - y0) / r * r;
            const auto columns = patch_columns(df);
            for (int y = y0; y < patch_y1; y += r) {
                const hn::Vec<decltype(df)> row[3] = {patch_row_term(df, f.slabs[0], y, 0),
                                                      patch_row_term(df, f.slabs[0], y, 1),
                                                      patch_row_term(df, f.slabs[0], y, 2)};
                for (int x = x0; x < patch_x1; x += 4, ++vectors)
                    patch(hn::Add(columns, hn::Set(df, float(x))), row, x, y);
            }
            windows.tile_rows = 0;
            for (int y = y0; y < patch_y1 && patch_x1 < x1; ++y) vectors += rows(y, patch_x1, x1);
        }
        windows.tile_rows = 0;
    }
    for (int y = patch_y1; y < y1; ++y) vectors += rows(y, x0, x1);
    return vectors;
}

/// render_lanes out of line, for the vectors of a row by columns that their taps do not fit.
template <Basis B, class DF>
HWY_NOINLINE std::int64_t render_lanes_apart(DF df, const RtFrame& f, int x, int x_end, int y, std::uint32_t* out,
                                             WindowUse& windows, const UniformRows<B, DF>* rows) {
    return render_lanes<B>(df, f, x, x_end, y, out, windows, rows);
}

/// Pixels [x0, x1) of film row y of a frame whose film is parallel to the slab and unrolled, by the block's columns'
/// taps: the vectors for_row_vectors would run (the full ones, a tail of 4 lanes or more, then single lanes), in a
/// loop of their own whose fallback is out of line (inlined, it cost this loop 6 %). Returns the vectors of df run.
template <Basis B, class DF>
HWY_INLINE std::int64_t render_row_by_columns(DF df, const RtFrame& f, const ColumnTaps<B, DF>* columns,
                                              int film_columns, const RowTaps<DF>& row_taps,
                                              const UniformRows<B, DF>& rows, int y, int x0, int x1, std::uint32_t* row,
                                              WindowUse& windows, std::int64_t& covered) {
    const hn::RebindToUnsigned<DF> du;
    const SlabRaySetup& s = f.slabs[0];
    const int n = int(hn::Lanes(df));
    const auto background = hn::Set(du, f.background);
    for (int k = 0; k < film_columns; ++k) {
        const int x = x0 + k * n;
        const bool full = x + n <= x1;
        HWY_ALIGN std::uint32_t tail[hn::MaxLanes(df)];
        std::uint32_t* dst = full ? row + x : tail;
        const ColumnTaps<B, DF>& c = columns[k];
        RgbaQ15<DF> acc(df);
        if (!row_taps.covered || !c.any) {
            hn::StoreU(background, du, dst);
        } else if (add_column_nodes<B, false>(df, s, c, row_taps, rows, acc)) {
            ++windows.vectors;
            hn::StoreU(hn::IfThenElse(hn::RebindMask(du, c.covered), acc.pack(), background), du, dst);
            covered += std::int64_t(hn::CountTrue(df, hn::And(c.covered, hn::FirstN(df, std::size_t(x1 - x)))));
        } else {
            covered += render_lanes_apart<B>(df, f, x, x1, y, dst, windows, &rows);
        }
        // (Nothing at or past x1 is written: another thread may own it.)
        if (!full) std::copy(tail, tail + (x1 - x), row + x);
    }
    const hn::CappedTag<float, 1> d1;
    const int x_single = x0 + film_columns * n;
    if (x_single < x1) {
        const UniformRows<B, hn::CappedTag<float, 1>> rows1(d1, row_tau(d1, s, float(y)), s.nt);
        for (int x = x_single; x < x1; ++x) covered += render_lanes<B>(d1, f, x, x1, y, row + x, windows, &rows1);
    }
    return film_columns;
}

template <Basis B> FetchCounts render_block_for(const RtFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    using DF = hn::ScalableTag<float>;
    const DF df;
    WindowUse windows{f.texel_windows};
    const bool uniform = B != Basis::linear && rows_share_tau(f);
    // Where the film is parallel to the slab and unrolled, the block's columns of vectors are found once.
    ColumnTaps<B, DF> columns[max_column_taps];
    int film_columns = 0;
    if constexpr (hn::MaxLanes(df) >= 4) {
        const int n = int(hn::Lanes(df));
        if (uniform && f.texel_windows && film_parallel_unrolled(f) && x1 - x0 <= max_column_taps * n) {
            // The vectors of df that for_row_vectors runs: the full ones, and a tail of 4 lanes or more.
            for (int x = x0; x + n <= x1 || (n > 4 && x1 - x >= 4); x += n)
                columns[film_columns++] = film_column<B>(df, f.slabs[0], x);
        }
    }
    std::int64_t covered = 0;
    const std::size_t w = std::size_t(f.width);
    const std::int64_t vectors = walk_block<B>(
        f, x0, x1, y0, y1, windows,
        [&](auto xf, const auto& row, int x, int y) {
            const hn::RebindToUnsigned<DF> du;
            const SlabRaySetup& s = f.slabs[0];
            const LaneSums<DF> sums = patch_lanes<B>(df, s, xf, row, windows);
            store_patch(du,
                        hn::IfThenElse(hn::RebindMask(du, sums.covered), sums.sums.pack(), hn::Set(du, f.background)),
                        out + std::size_t(y) * w + std::size_t(x), w);
            covered += std::int64_t(hn::CountTrue(df, sums.covered));
        },
        [&](int y, int xa, int xb) {
            std::uint32_t* row = out + std::size_t(y) * w;
            if (!uniform)
                return for_row_vectors(df, xa, xb, row, [&](auto d, int x, std::uint32_t* dst) {
                    covered += render_lanes<B>(d, f, x, xb, y, dst, windows, nullptr);
                });
            // (Each vector width finds tau with its own operations, as its lanes do.)
            const SlabRaySetup& s = f.slabs[0];
            const UniformRows<B, DF> rows(df, row_tau(df, s, float(y)), s.nt);
            if (film_columns > 0 && xa == x0 && xb == x1)
                return render_row_by_columns<B>(df, f, columns, film_columns, film_row(df, s, float(y)), rows, y, x0,
                                                x1, row, windows, covered);
            return for_row_vectors(df, xa, xb, row, [&](auto d, int x, std::uint32_t* dst) {
                if constexpr (hn::MaxLanes(d) == 1) {
                    const UniformRows<B, decltype(d)> rows1(d, row_tau(d, s, float(y)), s.nt);
                    covered += render_lanes<B>(d, f, x, xb, y, dst, windows, &rows1);
                } else {
                    covered += render_lanes<B>(d, f, x, xb, y, dst, windows, &rows);
                }
            });
        });
    return {vectors, windows.vectors, covered};
}

/// The sums form of render_block_for: rows of `sums` hold planes R|B and G|A, f.width words each; rows of `coverage`
/// f.width bytes, 1 or 0.
template <Basis B>
FetchCounts sum_block_for(const RtFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* sums,
                          std::uint8_t* coverage) {
    WindowUse windows{f.texel_windows};
    std::int64_t covered = 0;
    const std::size_t w = std::size_t(f.width);
    const std::int64_t vectors = walk_block<B>(
        f, x0, x1, y0, y1, windows,
        [&](auto xf, const auto& row, int x, int y) {
            const hn::ScalableTag<float> df;
            const hn::RebindToUnsigned<decltype(df)> du;
            const LaneSums<hn::ScalableTag<float>> p = patch_lanes<B>(df, f.slabs[0], xf, row, windows);
            const auto m = hn::RebindMask(du, p.covered);
            std::uint32_t* at = sums + std::size_t(y) * 2 * w + std::size_t(x);
            store_patch(du, hn::IfThenElseZero(m, p.sums.rb), at, 2 * w);
            store_patch(du, hn::IfThenElseZero(m, p.sums.ga), at + w, 2 * w);
            HWY_ALIGN std::uint32_t lanes[hn::MaxLanes(du)];
            hn::Store(hn::IfThenElseZero(m, hn::Set(du, 1u)), du, lanes);
            for (std::size_t i = 0; i < hn::Lanes(du); ++i)
                coverage[std::size_t(y + int(i / 4)) * w + std::size_t(x) + i % 4] = std::uint8_t(lanes[i]);
            covered += std::int64_t(hn::CountTrue(df, p.covered));
        },
        [&](int y, int xa, int xb) {
            std::uint32_t* row = sums + std::size_t(y) * 2 * w;
            std::uint8_t* coverage_row = coverage + std::size_t(y) * w;
            return for_row_vectors_planes<2>(
                hn::ScalableTag<float>(), xa, xb, {row, row + w},
                [&](auto d, int x, const std::array<std::uint32_t*, 2>& dst) {
                    const hn::RebindToUnsigned<decltype(d)> du;
                    const LaneSums<decltype(d)> l = sum_lanes<B>(d, f, x, y, windows);
                    const auto m = hn::RebindMask(du, l.covered);
                    hn::StoreU(hn::IfThenElseZero(m, l.sums.rb), du, dst[0]);
                    hn::StoreU(hn::IfThenElseZero(m, l.sums.ga), du, dst[1]);
                    // The coverage bytes go straight to the row: x is the lanes' position in it even where dst is
                    // the tail's buffer, and only the lanes before xb are written.
                    HWY_ALIGN std::uint32_t lanes[hn::MaxLanes(du)];
                    hn::Store(hn::IfThenElseZero(m, hn::Set(du, 1u)), du, lanes);
                    const int in_row = std::min(int(hn::Lanes(d)), xb - x);
                    for (int i = 0; i < in_row; ++i) coverage_row[x + i] = std::uint8_t(lanes[i]);
                    covered += std::int64_t(hn::CountTrue(d, hn::And(l.covered, hn::FirstN(d, std::size_t(xb - x)))));
                });
        });
    return {vectors, windows.vectors, covered};
}

FetchCounts RenderBlock(const RtFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    switch (f.basis) {
    case Basis::constant:
        return render_block_for<Basis::constant>(f, x0, x1, y0, y1, out);
    case Basis::linear:
        return render_block_for<Basis::linear>(f, x0, x1, y0, y1, out);
    case Basis::bilinear:
        return render_block_for<Basis::bilinear>(f, x0, x1, y0, y1, out);
    case Basis::cubic:
        return render_block_for<Basis::cubic>(f, x0, x1, y0, y1, out);
    }
    return {};
}

FetchCounts SumBlock(const RtFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* sums, std::uint8_t* coverage) {
    switch (f.basis) {
    case Basis::constant:
        return sum_block_for<Basis::constant>(f, x0, x1, y0, y1, sums, coverage);
    case Basis::linear:
        return sum_block_for<Basis::linear>(f, x0, x1, y0, y1, sums, coverage);
    case Basis::bilinear:
        return sum_block_for<Basis::bilinear>(f, x0, x1, y0, y1, sums, coverage);
    case Basis::cubic:
        return sum_block_for<Basis::cubic>(f, x0, x1, y0, y1, sums, coverage);
    }
    return {};
}

void PackQ15Sums(const std::uint32_t* rb, const std::uint32_t* ga, int count, std::uint32_t* out) {
    for_row_vectors(hn::ScalableTag<float>(), 0, count, out, [&](auto d, int x, std::uint32_t* dst) {
        const hn::RebindToUnsigned<decltype(d)> du;
        // A row's tail vector reaches past `count` (row_vectors-inl.h): read it through a zero-padded copy.
        const auto load = [&](const std::uint32_t* p) {
            if (x + int(hn::Lanes(du)) <= count) return hn::LoadU(du, p + x);
            HWY_ALIGN std::uint32_t padded[hn::MaxLanes(du)] = {};
            std::copy(p + x, p + count, padded);
            return hn::Load(du, padded);
        };
        const RgbaQ15<decltype(d)> acc(load(rb), load(ga));
        hn::StoreU(acc.pack(), du, dst);
    });
}

const char* TargetName() {
    return hwy::TargetName(HWY_TARGET);
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(RenderBlock);
HWY_EXPORT(SumBlock);
HWY_EXPORT(PackQ15Sums);
HWY_EXPORT(TargetName);

FetchCounts rt_sum_block(const RtFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* sums,
                         std::uint8_t* coverage) {
    return HWY_DYNAMIC_DISPATCH(SumBlock)(frame, x0, x1, y0, y1, sums, coverage);
}

void pack_q15_sums(const std::uint32_t* rb, const std::uint32_t* ga, int count, std::uint32_t* out) {
    HWY_DYNAMIC_DISPATCH(PackQ15Sums)(rb, ga, count, out);
}

FetchCounts rt_render_block(const RtFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    return HWY_DYNAMIC_DISPATCH(RenderBlock)(frame, x0, x1, y0, y1, out);
}

const char* rt_simd_target() {
    apply_simd_limit_from_environment();
    return HWY_DYNAMIC_DISPATCH(TargetName)();
}

} // namespace lumigraph::detail
#endif
