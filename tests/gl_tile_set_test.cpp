// SPDX-License-Identifier: MIT
// The GL-free parts of `gl`: Hilbert curve, tile grids, visible pieces and the texture cache's statistics.
#include "lumigraph/analysis/tile_access.h"
#include "lumigraph/core/error.h"
#include "lumigraph/lightfield/camera_paths.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/hilbert.h"
#include "lumigraph/parallel/node_assignment.h"
#include "lumigraph/render/tiled/tile_cache.h"
#include "lumigraph/render/tiled/tile_pieces.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

using namespace lumigraph;

TEST(Hilbert, RanksAreAPermutationAndConsecutiveNodesAreNeighbours) {
    for (int n : {2, 4, 8, 32}) {
        const std::vector<int> rank = hilbert_ranks(n, n);
        std::vector<int> at(rank.size(), -1);
        for (std::size_t c = 0; c < rank.size(); ++c) at[std::size_t(rank[c])] = int(c);
        for (int c : at) ASSERT_GE(c, 0);
        for (std::size_t r = 1; r < at.size(); ++r) {
            const int dx = std::abs(at[r] % n - at[r - 1] % n), dy = std::abs(at[r] / n - at[r - 1] / n);
            EXPECT_EQ(dx + dy, 1) << n << " " << r;
        }
    }
    const std::vector<int> odd = hilbert_ranks(5, 3); // not a power of two: still a permutation
    EXPECT_EQ(std::set<int>(odd.begin(), odd.end()).size(), 15u);
}

TEST(TileGrid, TilesOwnEveryFootprintOnceAndStoreTheirBorder) {
    for (int samples : {1, 2, 3, 7, 32, 256})
        for (int tiles : {1, 2, 3, 4, 8}) {
            const TileGrid g = make_tile_grid(samples, tiles);
            EXPECT_LE(g.count, std::max(tiles, 1));
            int own = 0;
            for (int t = 0; t < g.count; ++t) own += g.own_end(t) - g.begin(t);
            EXPECT_EQ(own, samples);
            for (int j0 = 0; j0 <= std::max(samples - 2, 0); ++j0) {
                const int t = g.tile_of(j0);
                EXPECT_GE(j0, g.begin(t));
                EXPECT_LE(std::min(j0 + 1, samples - 1), g.stored_end(t) - 1); // the footprint's upper texel is stored
            }
        }
    EXPECT_EQ(make_tile_grid(256, 4).size, 64);
    EXPECT_EQ(make_tile_grid(256, 4).count, 4);
}

TEST(TileSet, MoreTilesUseFewerTexelsAndPipesSplitTheNodes) {
    const std::vector<SlabGeometry> g{benchmark_slab_geometry(16, 16, 64, 64)};
    const Camera c = Camera::look_at({0.3, 0.2, 2.5}, {0, 0, 0}, {0, 1, 0}, 36, 64, 64);
    double last = 1e30;
    for (int tiles : {1, 2, 4, 8}) {
        const TileLayout layout(g, tiles);
        const auto one = hilbert_node_assignment(g, 1);
        const auto pieces = visible_tile_pieces(g, layout, c, Basis::bilinear, one, -1);
        double used = 0;
        std::set<std::size_t> ids;
        for (const TilePiece& p : pieces) {
            used += double(p.own_texels);
            ids.insert(p.tile);
            EXPECT_GE(p.vertex_count, 3);
        }
        EXPECT_EQ(ids.size(), pieces.size()); // each tile once
        EXPECT_LT(used, last);
        last = used;
        const auto three = hilbert_node_assignment(g, 3);
        std::size_t split = 0;
        for (int p = 0; p < 3; ++p) split += visible_tile_pieces(g, layout, c, Basis::bilinear, three, p).size();
        EXPECT_EQ(split, pieces.size());
    }
}

TEST(TileCache, AStillCameraHasNoNewOrOldTexelsAfterTheFirstFrame) {
    const std::vector<SlabGeometry> g = box_slab_geometries(2, 8, 8, 64, 64);
    const std::vector<Camera> still(5, Camera::look_at({0.2, 0.1, 3.5}, {0, 0, -0.1}, {0, 1, 0}, 40, 64, 64));
    GlOptions o;
    o.tiles = 4;
    o.pipes = 2;
    const auto s = analyze_tile_access(g, still, Basis::cubic, o);
    ASSERT_EQ(s.size(), 5u);
    EXPECT_GT(s[0].used, 0);
    EXPECT_EQ(s[0].added, s[0].used);
    EXPECT_EQ(s[0].bound, 0);
    for (std::size_t n = 1; n < s.size(); ++n) {
        EXPECT_EQ(s[n].added, 0);
        EXPECT_EQ(s[n].dropped, 0);
        EXPECT_EQ(s[n].bound, s[n].used);
        EXPECT_EQ(s[n].uploaded, 0);
    }
}

TEST(TileCache, ASmallCacheRebindsAndAMovingCameraHasNewAndOldTexels) {
    const std::vector<SlabGeometry> g{benchmark_slab_geometry(16, 16, 64, 64)};
    const auto path = make_camera_path(PathKind::wobble, g[0], 20, 64, 64, 36);
    GlOptions o;
    o.tiles = 2;
    o.cache_mb = 1;
    o.max_texture_objects = 16;
    const auto s = analyze_tile_access(g, path, Basis::bilinear, o);
    const TexelStats m = mean_texel_stats(s, 1);
    EXPECT_GT(m.added, 0);
    EXPECT_GT(m.dropped, 0);
    EXPECT_GT(m.uploaded, 0);
    EXPECT_LT(m.bound, m.used);
    GlOptions bad;
    bad.tiles = 0;
    EXPECT_THROW(analyze_tile_access(g, path, Basis::bilinear, bad), Error);
}
