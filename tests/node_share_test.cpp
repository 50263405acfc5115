// SPDX-License-Identifier: MIT
// Rendering by node shares without MPI: the fixed-point sums of disjoint shares of the ST nodes (read from the
// container share by share) add up to exactly the single-process image, for rt, sw and gl, every basis, one and
// several slabs; the sample-balanced deal gives every part its share of every slab.
#include "support/gl.h"
#include "support/light_fields.h"
#include "support/temp_folder.h"
#include "support/views.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/io/container.h"
#include "lumigraph/parallel/node_assignment.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/renderer_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

struct Shares {
    std::vector<LightField> light_fields;
    std::vector<std::shared_ptr<NodeShare>> shares;
};

/// The container at `path` cut into `parts` shares as a distributed render cuts it, each read on its own.
Shares read_shares(const std::string& path, int parts) {
    const ContainerInfo info = read_container_info(path);
    const auto owner = sample_balanced_node_assignment(info.slabs, parts);
    Shares s;
    for (int p = 0; p < parts; ++p) {
        auto share = std::make_shared<NodeShare>();
        for (const auto& slab : owner) {
            std::vector<std::uint8_t> mine(slab.size());
            for (std::size_t n = 0; n < slab.size(); ++n) mine[n] = slab[n] == p;
            share->owned.push_back(std::move(mine));
        }
        s.light_fields.push_back(read_light_field_share(path, share->owned));
        s.shares.push_back(share);
    }
    // sw's contrasts: the shares' subsets or-ed together and their curvature sums added, as the ranks do.
    const LightField whole = read_light_field(path);
    for (std::size_t si = 0; si < info.slabs.size(); ++si) {
        std::vector<Rgba8> all;
        std::uint64_t squares = 0;
        for (const LightField& lf : s.light_fields) {
            squares += detail::uv_curvature_squares(lf.slab(int(si)));
            const std::vector<Rgba8> part = detail::node_contrast_samples(lf.slab(int(si)));
            if (all.empty()) all.assign(part.size(), Rgba8{0, 0, 0, 0});
            for (std::size_t n = 0; n < part.size(); ++n)
                all[n] = Rgba8{std::uint8_t(all[n].r | part[n].r), std::uint8_t(all[n].g | part[n].g),
                               std::uint8_t(all[n].b | part[n].b), std::uint8_t(all[n].a | part[n].a)};
        }
        EXPECT_EQ(squares, detail::uv_curvature_squares(whole.slab(int(si)))) << "the shares' sums add up exactly";
        const SlabContrast c{detail::node_contrast_of_samples(info.slabs[si], all),
                             detail::uv_curvature_of_squares(info.slabs[si], squares)};
        for (auto& share : s.shares) share->contrasts.push_back(c);
    }
    return s;
}

/// The frame of `camera` from every share's sums, added in share order.
Image render_by_shares(const Shares& s, const std::string& method, RenderOptions options, WorkerPool& pool,
                       const Camera& camera, std::int64_t& covered) {
    std::vector<SumImage> total;
    std::unique_ptr<Renderer> last;
    for (std::size_t p = 0; p < s.shares.size(); ++p) {
        options.share = s.shares[p];
        auto r = make_renderer(method, s.light_fields[p], options, pool);
        FrameStats stats;
        std::vector<SumImage> sums = r->render_sums(camera, stats);
        if (total.empty()) {
            total = std::move(sums);
        } else {
            for (std::size_t n = 0; n < sums.size(); ++n)
                add_sum_words(sums[n].words.data(), total[n].words.data(), sums[n].words.size());
        }
        last = std::move(r);
    }
    std::vector<Image> resolved(total.size());
    std::int64_t resolved_covered = 0;
    for (std::size_t n = 0; n < total.size(); ++n) resolved_covered += resolve_sums(total[n], resolved[n]);
    Image out;
    covered = last->finish_sums(camera, resolved, resolved_covered, out);
    return out;
}

/// `opaque`: a smooth opaque light field instead of ramps and noise in every channel (gl texture-filter's single
/// renders then carry the weight in alpha, its sums apart).
void expect_shares_match(const std::string& method, int slabs, const MethodOptions& method_options = {},
                         bool opaque = false) {
    TempFolder folder;
    const std::string path = (folder.path() / "lf.h5").string();
    const std::vector<SlabGeometry> geometries = slabs == 1
                                                     ? std::vector<SlabGeometry>{benchmark_slab_geometry(7, 5, 24, 20)}
                                                     : box_slab_geometries(slabs, 5, 5, 16, 16);
    write_light_field(path, opaque ? smooth_light_field(geometries) : ramp_noise_light_field(geometries, 7));
    const LightField whole = read_light_field(path);
    WorkerPool pool(2);
    std::vector<Camera> views =
        slabs == 1 ? std::vector<Camera>{off_axis_view({40, 32}), oblique_view({37, 29})} : box_views({40, 32});
    if (slabs == 1)
        // Flat films: unrolled (rt's rows share one t axis, which its sums find per lane), then rolled (rt's
        // patches and tiles; rt_kernel.cpp).
        for (const double degrees : {0.0, 30.0, 80.0}) {
            const double a = degrees * M_PI / 180;
            views.push_back(
                Camera::look_at({0.1, -0.05, 3.0}, {0.1, -0.05, 0}, {std::sin(a), std::cos(a), 0}, 70, 42, 37));
        }
    if (slabs == 1)
        // A film parallel to the slab, unrolled, its left columns and top rows uncovered, 45 pixels wide (a tail of
        // 5 lanes or more for 8 and 16): rt's render finds its columns' taps once per block (column_taps-inl.h), its
        // sums per vector.
        views.push_back(Camera::look_at({0.45, 0.3, 2.2}, {0.45, 0.3, 0}, {0, 1, 0}, 60, 45, 31));
    if (method == "gl") {
        // gl's sums carry a lens (rt's and sw's refuse one): a focal plane off UV and a wide aperture, whose
        // weights near the grid's edge need not add up to one.
        Camera lens = off_axis_view({40, 32});
        lens.focal_plane_z = -0.3;
        lens.aperture = 3.5;
        views.push_back(lens);
    }
    std::vector<Shares> by_parts;
    for (const int parts : {1, 2, 3, 4}) by_parts.push_back(read_shares(path, parts));
    for (const Basis basis : {Basis::constant, Basis::linear, Basis::bilinear, Basis::cubic}) {
        RenderOptions options;
        options.basis = basis;
        options.background = Rgba8{10, 20, 30, 40};
        options.method = method_options;
        auto single = make_renderer(method, whole, options, pool);
        for (const Shares& s : by_parts) {
            const int parts = int(s.shares.size());
            for (std::size_t v = 0; v < views.size(); ++v) {
                Image expected;
                const FrameStats stats = single->render(views[v], expected);
                std::int64_t covered = 0;
                const Image got = render_by_shares(s, method, options, pool, views[v], covered);
                ASSERT_EQ(got.width(), expected.width());
                ASSERT_EQ(got.height(), expected.height());
                EXPECT_TRUE(std::equal(got.data(), got.data() + std::size_t(got.width()) * got.height(),
                                       expected.data(), [](Rgba8 a, Rgba8 b) { return pack_rgba(a) == pack_rgba(b); }))
                    << method << " " << basis_name(basis) << " " << parts << " shares, view " << v;
                EXPECT_EQ(covered, stats.covered) << method << " " << basis_name(basis) << " " << parts;
            }
        }
    }
}

} // namespace

TEST(NodeShare, BalancedDealSpreadsEverySlab) {
    const std::vector<SlabGeometry> slabs = box_slab_geometries(3, 5, 7, 8, 8);
    for (const int parts : {1, 2, 3, 4, 6}) {
        const auto owner = sample_balanced_node_assignment(slabs, parts);
        std::vector<std::size_t> load(std::size_t(parts), 0);
        for (std::size_t s = 0; s < slabs.size(); ++s) {
            std::vector<int> per_part(std::size_t(parts), 0);
            for (const int p : owner[s]) {
                ASSERT_GE(p, 0);
                ASSERT_LT(p, parts);
                ++per_part[std::size_t(p)];
                load[std::size_t(p)] += slabs[s].node_pixels();
            }
            const auto [lo, hi] = std::minmax_element(per_part.begin(), per_part.end());
            EXPECT_LE(*hi - *lo, 1) << "slab " << s << ", " << parts << " parts";
        }
        const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
        EXPECT_LE(*hi - *lo, slabs[0].node_pixels()) << parts << " parts"; // the remainders rotate
    }
}

namespace {

/// Expects `share` to read like `whole` at the owned nodes and as zeros everywhere else.
void expect_share_reads(const LightField& share, const LightField& whole, const std::vector<std::uint8_t>& owned) {
    const SlabGeometry& g = whole.slab(0).geometry();
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            const Rgba8* a = share.slab(0).node_image(i, k);
            const Rgba8* b = whole.slab(0).node_image(i, k);
            const bool mine = owned[std::size_t(k * g.ns + i)] != 0;
            for (std::size_t n = 0; n < g.node_pixels(); ++n)
                ASSERT_EQ(pack_rgba(a[n]), mine ? pack_rgba(b[n]) : 0u) << i << "," << k;
        }
}

/// Resident bytes (smaps "Rss") of this process's mappings that overlap [begin, end).
std::size_t resident_bytes_in(const void* begin, const void* end) {
    std::FILE* f = std::fopen("/proc/self/smaps", "r");
    if (!f) return 0;
    char line[512];
    bool inside = false;
    std::size_t kib = 0;
    while (std::fgets(line, sizeof line, f)) {
        unsigned long lo = 0, hi = 0, rss = 0;
        if (std::sscanf(line, "%lx-%lx ", &lo, &hi) == 2 && std::strchr(line, '-') < std::strchr(line, ' '))
            inside = lo < reinterpret_cast<std::uintptr_t>(end) && hi > reinterpret_cast<std::uintptr_t>(begin);
        else if (inside && std::sscanf(line, "Rss: %lu kB", &rss) == 1)
            kib += rss;
    }
    std::fclose(f);
    return kib * 1024;
}

} // namespace

TEST(NodeShare, ShareHoldsOnlyItsNodes) {
    TempFolder folder;
    const std::string path = (folder.path() / "lf.h5").string();
    const SlabGeometry g = benchmark_slab_geometry(4, 4, 8, 8);
    write_light_field(path, noise_light_field({g}, 3));
    const LightField whole = read_light_field(path);
    std::vector<std::vector<std::uint8_t>> owned{std::vector<std::uint8_t>(16, 0)};
    owned[0][5] = owned[0][10] = 1;
    const LightField share = read_light_field_share(path, owned);
    // Two node images and the zero image that stands for the rest (and a little padding), not the slab.
    EXPECT_EQ(share.slab(0).held_bytes(),
              (3 * g.node_pixels() + std::size_t(g.nu) + Slab::share_padding_texels) * sizeof(Rgba8));
    expect_share_reads(share, whole, owned[0]);
    // A compressed container is decoded, then cut into a compact store of the same images.
    const std::string packed = (folder.path() / "bc1.h5").string();
    WorkerPool pool(1);
    write_compressed_light_field(packed, {encode_bc1(whole.slab(0), Bc1Options{}, pool)});
    const LightField decoded = read_light_field(packed);
    const LightField compact = read_light_field_share(packed, owned);
    EXPECT_EQ(compact.slab(0).stored_texels(), 3 * g.node_pixels() + std::size_t(g.nu) + Slab::share_padding_texels);
    expect_share_reads(compact, decoded, owned[0]);
}

TEST(NodeShare, MappedShareMakesOnlyItsNodesResident) {
    // Node images of 4 pages, every fourth node owned: reading every node (the foreign ones through the zero image)
    // makes the owned images resident and nothing of the others (one mapping of the whole slab would fault every
    // node in: the kernel maps 16 pages around each fault).
    TempFolder folder;
    const std::string path = (folder.path() / "lf.h5").string();
    const SlabGeometry g = benchmark_slab_geometry(16, 16, 64, 64);
    write_light_field(path, noise_light_field({g}, 5));
    std::vector<std::vector<std::uint8_t>> owned{std::vector<std::uint8_t>(256, 0)};
    for (std::size_t n = 1; n < 256; n += 4) owned[0][n] = 1;
    const LightField share = read_light_field_share(path, owned);
    const Slab& slab = share.slab(0);
    std::uint64_t sum = 0;
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            for (std::size_t n = 0; n < g.node_pixels(); ++n) sum += slab.node_image(i, k)[n].r;
    EXPECT_GT(sum, 0u);
    const std::size_t node_bytes = g.node_pixels() * sizeof(Rgba8), owned_bytes = 64 * node_bytes;
    const std::size_t resident = resident_bytes_in(slab.samples(), slab.samples() + slab.stored_texels());
    EXPECT_GE(resident, owned_bytes);
    // The owned images, the zero image and its padding, and at most two partial pages at each owned image's ends.
    EXPECT_LE(resident, owned_bytes + slab.held_bytes() - owned_bytes + 64 * 2 * 4096 + 4096);
    EXPECT_LT(resident, g.sample_bytes() / 2);
}

TEST(NodeShare, AShareSlabReadsEveryNodesDepth) {
    // Depth maps are dense whatever the slab stores: node (i, k)'s map is the (k ns + i)-th, owned or not.
    const SlabGeometry g = benchmark_slab_geometry(4, 3, 5, 2);
    std::vector<std::uint8_t> owned(12, 0);
    owned[1] = owned[7] = 1;
    Slab share = Slab::share(g, owned);
    auto depth = std::make_shared<std::vector<float>>(g.sample_count());
    for (std::size_t n = 0; n < depth->size(); ++n) (*depth)[n] = -float(n / g.node_pixels()) * 0.01f;
    share.set_depth(depth, DepthOrigin::unknown, "test");
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            EXPECT_EQ(share.node_depth(i, k)[g.node_pixels() - 1], -float(k * g.ns + i) * 0.01f) << i << "," << k;
}

TEST(NodeShare, RtSharesAddUpToTheSingleRender) {
    expect_shares_match("rt", 1);
    expect_shares_match("rt", 3);
}

TEST(NodeShare, SwSharesAddUpToTheSingleRender) {
    expect_shares_match("sw", 1);
    expect_shares_match("sw", 3);
}

TEST(NodeShare, GlSharesAddUpToTheSingleRender) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    expect_shares_match("gl", 1);
}

TEST(NodeShare, GlTextureFilterSharesAddUpToTheSingleRender) {
    LUMIGRAPH_SKIP_WITHOUT_GL();
    MethodOptions filtered;
    filtered.set("texture-filter", 1);
    expect_shares_match("gl", 1, filtered);
    expect_shares_match("gl", 1, filtered, true);
}
