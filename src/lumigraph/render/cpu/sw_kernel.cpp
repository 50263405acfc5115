// SPDX-License-Identifier: MIT
// The shear-warp kernels: reconstruction of the sheared intermediate on the ST plane (affine indices, no division)
// and the bilinear warp onto the film plane, compiled for every Highway target and dispatched once at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/sw_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/render/cpu/column_taps-inl.h"
#include "lumigraph/render/cpu/lens_sums-inl.h"
#include "lumigraph/render/cpu/node_sums-inl.h"
#include "lumigraph/render/cpu/row_vectors-inl.h"
#include "lumigraph/render/cpu/simd_limit.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/sw_separable_warp-inl.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

#include <algorithm>
#include <cmath>
#if HWY_ARCH_X86
#include <xmmintrin.h> // _mm_sfence
#endif
#include <utility>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
// Helpers live in their own namespace, apart from rt_kernel.cpp's in the same per-target namespace.
namespace sw {

// ---- Reconstruction on the ST plane --------------------------------------------------------------------------------

/// sigma and mu of intermediate columns i .. i + Lanes(df) - 1, the same in every row: affine in the column (no
/// division) and clamped to the grid (the margin lies partly outside it), or the constant basis's pieces' tables.
template <Basis B, class DF>
HWY_INLINE void intermediate_columns(DF df, const SlabRaySetup& s, const SwSlabSetup& w, int i, hn::Vec<DF>& sigma,
                                     hn::Vec<DF>& mu) {
    if constexpr (B == Basis::constant) {
        // The pieces' columns (SwSlabSetup), padded by the renderer for the row's last vector.
        sigma = hn::LoadU(df, w.column_sigma.data() + i);
        mu = hn::LoadU(df, w.column_mu.data() + i);
    } else {
        const auto fi = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(i)));
        sigma = hn::Min(hn::Max(hn::MulAdd(fi, hn::Set(df, w.sigma_b), hn::Set(df, w.sigma_a)), hn::Zero(df)),
                        hn::Set(df, float(s.ns - 1)));
        mu = hn::MulAdd(fi, hn::Set(df, w.mu_b), hn::Set(df, w.mu_a));
    }
}

/// Intermediate texels i .. i + Lanes(df) - 1 of a row: tau and nu constant along it, and every lane reconstructed
/// with rt's code (node_sums-inl.h). `rows`: the row's node rows and weights, found once per row.
template <Basis B, class DF>
HWY_INLINE RgbaQ15<DF> intermediate_lanes(DF df, const SlabRaySetup& s, const SwSlabSetup& w,
                                          const UniformRows<B, DF>& rows, float tau, float nu, int i,
                                          WindowUse& windows) {
    SlabLanes<DF> l;
    intermediate_columns<B>(df, s, w, i, l.sigma, l.mu);
    l.tau = hn::Set(df, tau);
    l.nu = hn::Set(df, nu);
    l.covered = hn::FirstN(df, hn::Lanes(df));
    return reconstruct_sums<B>(df, s, l, l.covered, windows, rows);
}

/// intermediate_lanes out of line: the few vectors that the columns' taps do not fit, kept apart from their loop.
template <Basis B, class DF>
HWY_NOINLINE RgbaQ15<DF> intermediate_lanes_apart(DF df, const SlabRaySetup& s, const SwSlabSetup& w,
                                                  const UniformRows<B, DF>& rows, float tau, float nu, int i,
                                                  WindowUse& windows) {
    return intermediate_lanes<B>(df, s, w, rows, tau, nu, i, windows);
}

/// The same through the camera's lens, as RGBA8 words: the per-node path of rt (lens_sums-inl.h), the indices affine
/// in the column or, for the constant basis's pieces (a lens without a widened kernel), the pieces' tables.
template <Basis B, class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> intermediate_lens_lanes(DF df, const SlabRaySetup& s, const SwSlabSetup& w,
                                                                     float tau, float nu, int i) {
    hn::Vec<DF> sigma, mu;
    if (B == Basis::constant && !w.column_sigma.empty()) {
        sigma = hn::LoadU(df, w.column_sigma.data() + i);
        mu = hn::LoadU(df, w.column_mu.data() + i);
    } else {
        const auto fi = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(i)));
        sigma = hn::Min(hn::Max(hn::MulAdd(fi, hn::Set(df, w.sigma_b), hn::Set(df, w.sigma_a)), hn::Zero(df)),
                        hn::Set(df, float(s.ns - 1)));
        mu = hn::MulAdd(fi, hn::Set(df, w.mu_b), hn::Set(df, w.mu_a));
    }
    return reconstruct_lens_lanes<B>(df, s, sigma, hn::Set(df, tau), mu, hn::Set(df, nu),
                                     hn::FirstN(df, hn::Lanes(df)));
}

template <Basis B> FetchCounts reconstruct_block_for(const SwFrame& f, int slab, int x0, int x1, int y0, int y1) {
    // The constant basis's pieces restart mu at every cell boundary: not monotonic across lanes.
    WindowUse windows{f.rt.texel_windows, B != Basis::constant};
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> d1;
    const SlabRaySetup& s = f.rt.slabs[std::size_t(slab)];
    const SwSlabSetup& w = f.slabs[std::size_t(slab)];
    using DF = hn::ScalableTag<float>;
    // Every row of the tile shares its columns' sigma and mu: their taps are found once (column_taps-inl.h).
    ColumnTaps<B, DF> columns[max_column_taps];
    int tile_columns = 0;
    if constexpr (hn::MaxLanes(df) >= 4 && B != Basis::linear) {
        const int n = int(hn::Lanes(df));
        if (!s.lens && windows.enabled && x1 - x0 <= max_column_taps * n) {
            // The vectors of df that for_row_vectors runs: the full ones, and a tail of 4 lanes or more.
            for (int x = x0; x + n <= x1 || (n > 4 && x1 - x >= 4); x += n) {
                hn::Vec<DF> sigma, mu;
                intermediate_columns<B>(df, s, w, x, sigma, mu);
                columns[tile_columns++] =
                    ColumnTaps<B, DF>(df, s, sigma, mu, hn::FirstN(df, hn::Lanes(df)), windows.monotone);
            }
        }
    }
    std::int64_t vectors = 0;
    for (int y = y0; y < y1; ++y) {
        float tau = 0, nu = 0;
        if (B == Basis::constant && !w.row_tau.empty()) {
            tau = w.row_tau[std::size_t(y)];
            nu = w.row_nu[std::size_t(y)];
        } else {
            tau = std::min(std::max(w.tau_a + w.tau_b * float(y), 0.0f), float(s.nt - 1));
            nu = w.nu_a + w.nu_b * float(y);
        }
        // Lanes past the row's end compute texels that exist only as clamped indices.
        if (s.lens) { // partial sums have no lens (SwRenderer::render_sums refuses one)
            vectors += for_row_vectors(df, x0, x1, w.pixels + std::size_t(y) * std::size_t(w.width),
                                       [&](auto d, int x, std::uint32_t* dst) {
                                           const hn::RebindToUnsigned<decltype(d)> du;
                                           hn::StoreU(intermediate_lens_lanes<B>(d, s, w, tau, nu, x), du, dst);
                                       });
            continue;
        }
        const UniformRows<B, hn::ScalableTag<float>> rows(df, tau, s.nt);
        const UniformRows<B, hn::CappedTag<float, 1>> rows1(d1, tau, s.nt);
        const RowTaps<DF> row_taps = tile_columns > 0 ? RowTaps<DF>(df, s, hn::Set(df, nu), true) : RowTaps<DF>();
        auto lanes = [&](auto d, int x) {
            if constexpr (hn::MaxLanes(d) == 1) {
                return intermediate_lanes<B>(d, s, w, rows1, tau, nu, x, windows);
            } else {
                const int column = (x - x0) / int(hn::Lanes(d));
                if (column < tile_columns) {
                    RgbaQ15<DF> acc(df);
                    if (add_column_nodes<B, true>(df, s, columns[column], row_taps, rows, acc)) {
                        ++windows.vectors;
                        return acc;
                    }
                    return intermediate_lanes_apart<B>(d, s, w, rows, tau, nu, x, windows);
                }
                return intermediate_lanes<B>(d, s, w, rows, tau, nu, x, windows);
            }
        };
        if (w.sums) {
            std::uint32_t* row = w.sums + std::size_t(y) * 2 * std::size_t(w.width);
            vectors += for_row_vectors_planes<2>(df, x0, x1, {row, row + w.width},
                                                 [&](auto d, int x, const std::array<std::uint32_t*, 2>& dst) {
                                                     const hn::RebindToUnsigned<decltype(d)> du;
                                                     const auto acc = lanes(d, x);
                                                     hn::StoreU(acc.rb, du, dst[0]);
                                                     hn::StoreU(acc.ga, du, dst[1]);
                                                 });
            continue;
        }
        vectors += for_row_vectors(df, x0, x1, w.pixels + std::size_t(y) * std::size_t(w.width),
                                   [&](auto d, int x, std::uint32_t* dst) {
                                       const hn::RebindToUnsigned<decltype(d)> du;
                                       hn::StoreU(lanes(d, x).pack(), du, dst);
                                   });
    }
    return {vectors, windows.vectors};
}

} // namespace sw

FetchCounts SwReconstructBlock(const SwFrame& f, int slab, int x0, int x1, int y0, int y1) {
    switch (f.rt.basis) {
    case Basis::constant:
        return sw::reconstruct_block_for<Basis::constant>(f, slab, x0, x1, y0, y1);
    case Basis::linear:
        return sw::reconstruct_block_for<Basis::linear>(f, slab, x0, x1, y0, y1);
    case Basis::bilinear:
        return sw::reconstruct_block_for<Basis::bilinear>(f, slab, x0, x1, y0, y1);
    case Basis::cubic:
        return sw::reconstruct_block_for<Basis::cubic>(f, slab, x0, x1, y0, y1);
    }
    return {};
}

namespace sw {

// ---- The warp
// --------------------------------------------------------------------------------------------------------

/// Bilinear sample of slab `w`'s intermediate at the lanes' rays (clamped to its texels), for the active lanes: by one
/// window per intermediate row where the lanes fit one (an unrotated view always does), else by gathers.
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> sample(DF df, const SwSlabSetup& w, const SlabLanes<DF>& h,
                                                    hn::Mask<DF> active, WindowUse& windows) {
    const hn::RebindToSigned<DF> di;
    // The intermediate as one node image.
    auto gx = hn::MulAdd(h.q, hn::Set(df, w.gx_b), hn::Set(df, w.gx_a));
    auto gy = hn::MulAdd(h.p, hn::Set(df, w.gy_b), hn::Set(df, w.gy_a));
    if (!w.column_offset.empty()) {
        // Constant basis: the piece of the lane's node, chosen as StAxis<constant> chooses it.
        gx = hn::Add(gx, piece_offset(df, h.sigma, w.column_offset));
        gy = hn::Add(gy, piece_offset(df, h.tau, w.row_offset));
    }
    const UvTaps<DF> q = bilinear_taps(df, gx, gy, w.width, w.height);
    RgbaQ15<DF> acc(df);
    if constexpr (hn::MaxLanes(df) >= 4) {
        UvWindow win;
        std::size_t first = 0, last = 0;
        if (windows.enabled &&
            find_active_uv_window(df, q, active, w.width, false,
                                  texel_phase(w.pixels, 0, w.width, std::int32_t(hn::Lanes(df))), win, first, last) &&
            std::int64_t(win.lowest_offset) + q.step_v + 2 * std::int64_t(hn::Lanes(df)) <=
                std::int64_t(w.width) * w.height) {
            const auto idx0 = hn::Sub(q.j0, hn::Set(di, win.j_lo));
            if (narrow_windows(df) && win.narrow)
                add_quad_windowed<true>(df, w.pixels + win.offset, q.step_u, q.step_v, idx0, q.w00, q.w10, q.w01, q.w11,
                                        acc);
            else
                add_quad_windowed<false>(df, w.pixels + win.offset, q.step_u, q.step_v, idx0, q.w00, q.w10, q.w01,
                                         q.w11, acc);
            ++windows.vectors;
            return acc.pack();
        }
    }
    add_quad_gathered(df, w.pixels, q.index, q.step_u, q.step_v, q.w00, q.w10, q.w01, q.w11, acc);
    return acc.pack();
}

/// Film pixels x .. x + Lanes(df) - 1 of row y; returns how many of those before x_end some slab covers.
template <class DF>
HWY_INLINE std::int64_t warp_lanes(DF df, const SwFrame& f, int x, int x_end, int y, std::uint32_t* out,
                                   WindowUse& windows) {
    using DU = hn::RebindToUnsigned<DF>;
    const DU du;
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const float yf = float(y);
    auto result = hn::Set(du, f.rt.background);
    const auto in_row = hn::FirstN(df, std::size_t(x_end - x));
    if (f.rt.slabs.size() == 1) {
        const SlabRaySetup& s = f.rt.slabs[0];
        std::int64_t covered = 0;
        if (s.eye_can_see && f.slabs[0].width > 0) {
            const auto h =
                intersect(df, s, film_ray(df, s, xf, yf, 0), film_ray(df, s, xf, yf, 1), film_ray(df, s, xf, yf, 2));
            if (!hn::AllFalse(df, h.covered)) {
                result = hn::IfThenElse(hn::RebindMask(du, h.covered), sample(df, f.slabs[0], h, h.covered, windows),
                                        result);
                covered = std::int64_t(hn::CountTrue(df, hn::And(h.covered, in_row)));
            }
        }
        hn::StoreU(result, du, out);
        return covered;
    }
    // Several slabs: the slab rule of rt, the same code (slab_lanes-inl.h).
    SlabLanes<DF> hits[max_slabs];
    hn::Mask<DF> chosen[max_slabs];
    choose_slabs(
        df, f.rt.slabs, xf, yf, [&](std::size_t i) { return f.slabs[i].width > 0; }, hits, chosen);
    std::int64_t covered = 0;
    for (std::size_t i = 0; i < f.rt.slabs.size(); ++i) {
        if (hn::AllFalse(df, chosen[i])) continue;
        result =
            hn::IfThenElse(hn::RebindMask(du, chosen[i]), sample(df, f.slabs[i], hits[i], chosen[i], windows), result);
        covered += std::int64_t(hn::CountTrue(df, hn::And(chosen[i], in_row)));
    }
    hn::StoreU(result, du, out);
    return covered;
}

/// Film pixels x .. x + Lanes(df) - 1 of row y of a block that block_covered holds: every lane covered, so the rays
/// need no slab rule; the very texels and weights of warp_lanes. `flat_inv`: 1 / R.z where it is the same for every
/// pixel (a film parallel to the slab planes), else 0 (each lane divides, as intersect() does).
template <class DF>
HWY_INLINE void warp_lanes_covered(DF df, const SwFrame& f, float flat_inv, int x, int y, std::uint32_t* out,
                                   WindowUse& windows) {
    const SlabRaySetup& s = f.rt.slabs[0];
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const float yf = float(y);
    const auto inv = flat_inv != 0 ? hn::Set(df, flat_inv) : hn::Div(hn::Set(df, 1.0f), film_ray(df, s, xf, yf, 2));
    SlabLanes<DF> h;
    h.q = hn::Mul(film_ray(df, s, xf, yf, 0), inv);
    h.p = hn::Mul(film_ray(df, s, xf, yf, 1), inv);
    h.sigma = h.tau = h.mu = h.nu = hn::Zero(df); // (read only by the constant basis's pieces, which take warp_lanes)
    h.covered = hn::FirstN(df, hn::Lanes(df));
    store_film(hn::RebindToUnsigned<DF>(), sample(df, f.slabs[0], h, h.covered, windows), out);
}

/// A patch of film pixels (slab_lanes-inl.h: patch_columns; xf its lanes' columns, row_q and row_p film_ray's row
/// terms) of a block that block_covered holds, on a film parallel to the slab planes (`inv` = 1 / R.z), with the
/// very texels and weights of warp_lanes_covered. A rolled view's row of lanes climbs across intermediate rows; a
/// patch's footprint fits a tile of `TileRows` intermediate rows (one load per row, then permutes instead of gathers)
/// where the intermediate is not much finer than the film. Stores into `film` (the patch's first pixel; rows `stride`
/// apart); returns whether the tile held the footprint.
template <int TileRows, class DF>
HWY_INLINE bool warp_patch_covered(DF df, const SwFrame& f, hn::Vec<DF> inv, hn::Vec<DF> xf, hn::Vec<DF> row_q,
                                   hn::Vec<DF> row_p, std::uint32_t* film, std::size_t stride) {
    const SlabRaySetup& s = f.rt.slabs[0];
    const SwSlabSetup& w = f.slabs[0];
    const hn::RebindToUnsigned<DF> du;
    const auto q = hn::Mul(hn::MulAdd(xf, hn::Set(df, s.dx[0]), row_q), inv);
    const auto p = hn::Mul(hn::MulAdd(xf, hn::Set(df, s.dx[1]), row_p), inv);
    const auto gx = hn::MulAdd(q, hn::Set(df, w.gx_b), hn::Set(df, w.gx_a));
    const auto gy = hn::MulAdd(p, hn::Set(df, w.gy_b), hn::Set(df, w.gy_a));
    const UvTaps<DF> uv = bilinear_taps(df, gx, gy, w.width, w.height);
    RgbaQ15<DF> acc(df);
    UvTile tile;
    constexpr int rows = patch_rows(DF());
    constexpr std::size_t corners[4] = {0, 3, 4 * rows - 4, 4 * rows - 1};
    const bool tiled = find_uv_tile<TileRows>(df, uv, w.width, w.height, corners, tile);
    if (tiled)
        add_quad_tiled<TileRows>(df, w.pixels + tile.offset, w.width, tile_index(df, uv, tile), uv.w00, uv.w10, uv.w01,
                                 uv.w11, acc);
    else
        add_quad_gathered(df, w.pixels, uv.index, uv.step_u, uv.step_v, uv.w00, uv.w10, uv.w01, uv.w11, acc);
    store_patch(du, acc.pack(), film, stride);
    return tiled;
}

} // namespace sw

FetchCounts SwWarpBlock(const SwFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    WindowUse windows{f.rt.texel_windows};
    const hn::ScalableTag<float> df;
    std::int64_t vectors = 0, covered = 0;
    auto general_row = [&](int y) {
        vectors += for_row_vectors(
            df, x0, x1, out + std::size_t(y) * std::size_t(f.rt.width),
            [&](auto d, int x, std::uint32_t* dst) { covered += sw::warp_lanes(d, f, x, x1, y, dst, windows); });
    };
    // A view square to the slab: the separable warp (texel_windows off: the general one everywhere, for tests).
    if (windows.enabled && sw::separable_warp_applies(f, x0, x1)) {
        vectors += sw::warp_block_separable(df, f, x0, x1, y0, y1, out, windows, covered, general_row);
    } else if (windows.enabled && block_covered(f, x0, x1, y0, y1)) {
        // Every pixel covered. On a film parallel to the slab planes (the benchmark view rolled) 1 / R.z is one
        // number, and patches take the block wherever a tile holds their footprint; by rows elsewhere, a row's
        // windows are tried only where a vector's lanes climb less than an intermediate row (a slight roll):
        // steeper, the attempt costs more than it wins.
        const SlabRaySetup& s = f.rt.slabs[0];
        const bool flat = s.dx[2] == 0.0f && s.dy[2] == 0.0f;
        const float flat_inv = flat ? 1.0f / s.r0[2] : 0.0f; // (every lane's division: IEEE rounds both alike)
        const double climb = std::abs(double(f.slabs[0].gy_b) * s.dx[1] * flat_inv) * double(hn::Lanes(df));
        WindowUse covered_windows{!flat || climb < 1.0};
        int patch_y1 = y0; // rows warped by patches, whose columns up to patch_x1
        if constexpr (hn::MaxLanes(df) >= 8) {
            // Patches of 4 x patch_rows pixels, whose footprint fits a tile of a few intermediate rows at any roll
            // (at a slight one as fast as a row's windows, measured).
            constexpr int rows = patch_rows(df);
            const int tile_rows = flat ? patch_tile_rows_for(df, s, flat_inv, f.slabs[0].gx_b, f.slabs[0].gy_b) : 0;
            if (tile_rows > 0 && x1 - x0 >= 4 && y1 - y0 >= rows) {
                const int patch_x1 = x0 + (x1 - x0) / 4 * 4;
                patch_y1 = y0 + (y1 - y0) / rows * rows;
                const std::size_t stride = std::size_t(f.rt.width);
                const auto inv = hn::Set(df, flat_inv), columns = patch_columns(df);
                for (int y = y0; y < patch_y1; y += rows) {
                    const auto row_q = patch_row_term(df, s, y, 0), row_p = patch_row_term(df, s, y, 1);
                    for (int x = x0; x < patch_x1; x += 4, ++vectors) {
                        const auto xf = hn::Add(columns, hn::Set(df, float(x)));
                        std::uint32_t* film = out + std::size_t(y) * stride + std::size_t(x);
                        windows.vectors += tile_rows == 4
                                               ? sw::warp_patch_covered<4>(df, f, inv, xf, row_q, row_p, film, stride)
                                               : sw::warp_patch_covered<8>(df, f, inv, xf, row_q, row_p, film, stride);
                    }
                }
                // The columns right of the patches, row by row.
                for (int y = y0; y < patch_y1 && patch_x1 < x1; ++y)
                    vectors += for_row_vectors(df, patch_x1, x1, out + std::size_t(y) * std::size_t(f.rt.width),
                                               [&](auto d, int x, std::uint32_t* dst) {
                                                   sw::warp_lanes_covered(d, f, flat_inv, x, y, dst, covered_windows);
                                               });
            }
        }
        for (int y = patch_y1; y < y1; ++y)
            vectors += for_row_vectors(df, x0, x1, out + std::size_t(y) * std::size_t(f.rt.width),
                                       [&](auto d, int x, std::uint32_t* dst) {
                                           sw::warp_lanes_covered(d, f, flat_inv, x, y, dst, covered_windows);
                                       });
        windows.vectors += covered_windows.vectors;
        covered += std::int64_t(x1 - x0) * (y1 - y0);
    } else {
        for (int y = y0; y < y1; ++y) general_row(y);
    }
#if HWY_ARCH_X86
    _mm_sfence(); // (the film's streamed stores, ordered before the work queue says the block is done)
#endif
    return {vectors, windows.vectors, covered};
}

const char* SwTargetName() {
    return hwy::TargetName(HWY_TARGET);
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(SwReconstructBlock);
HWY_EXPORT(SwWarpBlock);
HWY_EXPORT(SwTargetName);

namespace {
FetchCounts reconstruct_texels(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1) {
    if (frame.depth_maps) return sw_reconstruct_block_with_depth(frame, slab, x0, x1, y0, y1);
    return HWY_DYNAMIC_DISPATCH(SwReconstructBlock)(frame, slab, x0, x1, y0, y1);
}
} // namespace

FetchCounts sw_reconstruct_block(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1) {
    const SwSlabSetup& w = frame.slabs[std::size_t(slab)];
    if (w.row_begin.empty()) return reconstruct_texels(frame, slab, x0, x1, y0, y1);
    // Each row cut to the texels the warp can read, widened to whole vectors of the widest target from x0 (a vector
    // costs the same however few of its lanes are wanted; a short tail goes lane by lane), runs of rows cut alike at
    // once; the rest of a pixels row gets the background.
    constexpr int vector = 16;
    auto cut = [&](int y) {
        const int begin = w.row_begin[std::size_t(y)], end = w.row_end[std::size_t(y)];
        if (begin >= x1 || end <= x0 || begin >= end) return std::pair{x0, x0}; // nothing of this tile
        const int a = x0 + (std::max(begin, x0) - x0) / vector * vector, b = std::min(end, x1);
        return std::pair{a, std::min(x1, a + (b - a + vector - 1) / vector * vector)};
    };
    FetchCounts counts;
    for (int y = y0; y < y1;) {
        const auto [a, b] = cut(y);
        int next = y + 1;
        while (next < y1 && cut(next) == std::pair{a, b}) ++next;
        if (a < b) counts += reconstruct_texels(frame, slab, a, b, y, next);
        if (w.pixels)
            for (int r = y; r < next; ++r) {
                std::uint32_t* row = w.pixels + std::size_t(r) * std::size_t(w.width);
                std::fill(row + x0, row + a, frame.rt.background);
                std::fill(row + b, row + x1, frame.rt.background);
            }
        y = next;
    }
    return counts;
}

FetchCounts sw_warp_block(const SwFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    return HWY_DYNAMIC_DISPATCH(SwWarpBlock)(frame, x0, x1, y0, y1, out);
}

const char* sw_simd_target() {
    apply_simd_limit_from_environment();
    return HWY_DYNAMIC_DISPATCH(SwTargetName)();
}

} // namespace lumigraph::detail
#endif
