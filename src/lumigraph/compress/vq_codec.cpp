// SPDX-License-Identifier: MIT
#include "lumigraph/compress/vq_codec.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_for.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <numeric>

namespace lumigraph {
namespace {

constexpr int max_beam = 64;

/// Blocks along t, s, v, u; block n is numbered in that order (u fastest), as the indices are stored.
struct BlockGrid {
    int bt = 0, bs = 0, bv = 0, bu = 0;
    BlockGrid(const SlabGeometry& g, const VqBlockShape& b)
        : bt(vq_blocks_along(g.nt, b.bt)), bs(vq_blocks_along(g.ns, b.bs)), bv(vq_blocks_along(g.nv, b.bv)),
          bu(vq_blocks_along(g.nu, b.bu)) {}
    std::size_t count() const { return std::size_t(bt) * bs * bv * bu; }
};

/// Copies block n's samples, [bt][bs][bv][bu][4], edge samples repeated past the slab's end.
void gather_block(const Slab& slab, const VqBlockShape& b, const BlockGrid& grid, std::size_t n, std::uint8_t* dst) {
    const SlabGeometry& g = slab.geometry();
    const int ju = int(n % grid.bu);
    n /= grid.bu;
    const int lv = int(n % grid.bv);
    n /= grid.bv;
    const int is = int(n % grid.bs);
    const int kt = int(n / grid.bs);
    for (int a = 0; a < b.bt; ++a) {
        const int k = std::min(kt * b.bt + a, g.nt - 1);
        for (int c = 0; c < b.bs; ++c) {
            const Rgba8* image = slab.node_image(std::min(is * b.bs + c, g.ns - 1), k);
            for (int e = 0; e < b.bv; ++e) {
                const Rgba8* row = image + std::size_t(std::min(lv * b.bv + e, g.nv - 1)) * g.nu;
                for (int f = 0; f < b.bu; ++f, dst += 4) std::memcpy(dst, row + std::min(ju * b.bu + f, g.nu - 1), 4);
            }
        }
    }
}

std::uint32_t squared_distance(const std::uint8_t* a, const std::uint8_t* b, int dims) {
    std::uint32_t sum = 0;
    for (int i = 0; i < dims; ++i) {
        const int d = int(a[i]) - int(b[i]);
        sum += std::uint32_t(d * d);
    }
    return sum;
}

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// Rounded mean of `count` vectors whose sums are `sums`.
void store_mean(const std::int64_t* sums, std::int64_t count, int dims, std::uint8_t* dst) {
    for (int d = 0; d < dims; ++d) dst[d] = std::uint8_t((sums[d] + count / 2) / count);
}

/// A complete binary tree of centroids in heap order (children of n: 2n+1, 2n+2); its leaves are the codebook.
struct CodeTree {
    int depth = 0, dims = 0;
    std::vector<std::uint8_t> centroids;

    int leaves() const { return 1 << depth; }
    int first_leaf() const { return leaves() - 1; }
    const std::uint8_t* at(int node) const { return centroids.data() + std::size_t(node) * dims; }
    std::uint8_t* at(int node) { return centroids.data() + std::size_t(node) * dims; }

    /// The leaf (0 .. leaves-1) found by keeping the `beam` nearest nodes per level (ties: the lower node).
    int search(const std::uint8_t* v, int beam) const {
        struct Candidate {
            std::uint32_t distance;
            int node;
            bool operator<(const Candidate& o) const {
                return distance != o.distance ? distance < o.distance : node < o.node;
            }
        };
        std::array<Candidate, 2 * max_beam> next;
        std::array<Candidate, max_beam> kept;
        kept[0] = {0, 0};
        int kept_count = 1;
        for (int level = 0; level < depth; ++level) {
            int n = 0;
            for (int c = 0; c < kept_count; ++c)
                for (int child = 2 * kept[c].node + 1; child <= 2 * kept[c].node + 2; ++child)
                    next[n++] = {squared_distance(v, at(child), dims), child};
            kept_count = std::min(beam, n);
            std::partial_sort(next.begin(), next.begin() + kept_count, next.begin() + n);
            std::copy_n(next.begin(), kept_count, kept.begin());
        }
        return kept[0].node - first_leaf();
    }
};

/// Splits tree node `node` (its training vectors are order[begin, end)) into its two children by 2-means,
/// started from the vector farthest from the node's centroid and the one farthest from that.
void split_node(CodeTree& tree, const std::vector<std::uint8_t>& train, std::vector<std::uint32_t>& order,
                std::size_t begin, std::size_t end, int node, int iterations,
                std::vector<std::pair<std::size_t, std::size_t>>& ranges) {
    const int dims = tree.dims;
    const int c0 = 2 * node + 1, c1 = 2 * node + 2;
    const auto vec = [&](std::size_t at) { return train.data() + std::size_t(order[at]) * dims; };
    std::memcpy(tree.at(c0), tree.at(node), std::size_t(dims));
    std::memcpy(tree.at(c1), tree.at(node), std::size_t(dims));
    ranges[std::size_t(c0)] = {begin, end};
    ranges[std::size_t(c1)] = {end, end};
    if (end - begin < 2) return;
    const auto farthest_from = [&](const std::uint8_t* from) {
        std::size_t best = begin;
        std::uint32_t best_distance = 0;
        for (std::size_t i = begin; i < end; ++i)
            if (const std::uint32_t d = squared_distance(vec(i), from, dims); d > best_distance) {
                best_distance = d;
                best = i;
            }
        return std::pair{best, best_distance};
    };
    const std::size_t a = farthest_from(tree.at(node)).first;
    const auto [b, spread] = farthest_from(vec(a));
    if (spread == 0) return; // all the same vector
    std::memcpy(tree.at(c0), vec(a), std::size_t(dims));
    std::memcpy(tree.at(c1), vec(b), std::size_t(dims));
    std::vector<std::uint8_t> side(end - begin);
    std::vector<std::int64_t> sums(2 * std::size_t(dims));
    const auto assign = [&] {
        for (std::size_t i = begin; i < end; ++i)
            side[i - begin] = squared_distance(vec(i), tree.at(c1), dims) < squared_distance(vec(i), tree.at(c0), dims);
    };
    for (int it = 0; it < iterations; ++it) {
        assign();
        std::fill(sums.begin(), sums.end(), 0);
        std::int64_t counts[2] = {0, 0};
        for (std::size_t i = begin; i < end; ++i) {
            const int s = side[i - begin];
            ++counts[s];
            const std::uint8_t* v = vec(i);
            std::int64_t* sum = sums.data() + std::size_t(s) * dims;
            for (int d = 0; d < dims; ++d) sum[d] += v[d];
        }
        for (int s = 0; s < 2; ++s)
            if (counts[s] > 0) store_mean(sums.data() + std::size_t(s) * dims, counts[s], dims, tree.at(s ? c1 : c0));
    }
    assign();
    std::vector<std::uint32_t> partitioned;
    partitioned.reserve(end - begin);
    for (int s = 0; s < 2; ++s)
        for (std::size_t i = begin; i < end; ++i)
            if (side[i - begin] == s) partitioned.push_back(order[i]);
    const std::size_t middle = begin + std::size_t(std::count(side.begin(), side.end(), std::uint8_t(0)));
    std::copy(partitioned.begin(), partitioned.end(), order.begin() + std::ptrdiff_t(begin));
    ranges[std::size_t(c0)] = {begin, middle};
    ranges[std::size_t(c1)] = {middle, end};
}

} // namespace

void validate_vq_options(const VqOptions& o, const std::string& source) {
    for (const int side : {o.block.bt, o.block.bs, o.block.bv, o.block.bu})
        if (side < 1 || side > max_vq_block_side)
            fail("{}: VQ block {}x{}x{}x{}: each side must be 1..{}", source, o.block.bt, o.block.bs, o.block.bv,
                 o.block.bu, max_vq_block_side);
    if (o.codebook_size < 2 || o.codebook_size > max_vq_codebook_size ||
        !std::has_single_bit(unsigned(o.codebook_size)))
        fail("{}: codebook size {}: expected a power of two in 2..{}", source, o.codebook_size, max_vq_codebook_size);
    if (o.train_blocks < 1 || o.train_blocks > (std::size_t(1) << 24))
        fail("{}: training blocks {}: expected 1..{}", source, o.train_blocks, 1 << 24);
    if (o.split_iterations < 0 || o.split_iterations > 100 || o.refine_iterations < 0 || o.refine_iterations > 100)
        fail("{}: VQ iterations {} (split), {} (refine): expected 0..100", source, o.split_iterations,
             o.refine_iterations);
    if (o.beam < 1 || o.beam > max_beam) fail("{}: VQ beam {}: expected 1..{}", source, o.beam, max_beam);
}

std::size_t vq_index_count(const SlabGeometry& g, const VqBlockShape& block) {
    return BlockGrid(g, block).count();
}

CompressedSlab encode_vq(const Slab& slab, const VqOptions& options, WorkerPool& pool) {
    validate_vq_options(options, "vq");
    const SlabGeometry& g = slab.geometry();
    const VqBlockShape& b = options.block;
    const BlockGrid grid(g, b);
    const std::size_t blocks = grid.count();
    const int dims = b.samples() * 4;

    // The training sample: every block where there are few, else a seeded draw (with replacement).
    const std::size_t train_count = std::min(blocks, options.train_blocks);
    std::vector<std::uint8_t> train(train_count * std::size_t(dims));
    guided_for(pool, train_count, [&](std::size_t t, int) {
        const std::size_t n = train_count == blocks ? t : splitmix64(options.seed * 0x100000001b3ull + t) % blocks;
        gather_block(slab, b, grid, n, train.data() + t * dims);
    });

    // The tree, level by level; the nodes of a level split in parallel (each touches its own range and children).
    CodeTree tree;
    tree.depth = std::countr_zero(unsigned(options.codebook_size));
    tree.dims = dims;
    tree.centroids.assign(std::size_t(2 * tree.leaves() - 1) * dims, 0);
    std::vector<std::uint32_t> order(train_count);
    std::iota(order.begin(), order.end(), 0u);
    std::vector<std::pair<std::size_t, std::size_t>> ranges(std::size_t(2 * tree.leaves() - 1));
    ranges[0] = {0, train_count};
    {
        std::vector<std::int64_t> sums(std::size_t(dims), 0);
        for (std::size_t t = 0; t < train_count; ++t)
            for (int d = 0; d < dims; ++d) sums[std::size_t(d)] += train[t * dims + std::size_t(d)];
        store_mean(sums.data(), std::int64_t(train_count), dims, tree.at(0));
    }
    for (int level = 0; level < tree.depth; ++level) {
        const int first = (1 << level) - 1;
        guided_for(pool, std::size_t(1) << level, [&](std::size_t item, int) {
            const int node = first + int(item);
            const auto [begin, end] = ranges[std::size_t(node)];
            split_node(tree, train, order, begin, end, node, options.split_iterations, ranges);
        });
    }

    // Lloyd steps on the leaves (assignment by the beam search), then every inner node is the mean below it.
    std::vector<std::uint16_t> nearest(train_count);
    for (int it = 0; it < options.refine_iterations; ++it) {
        guided_for(pool, train_count, [&](std::size_t t, int) {
            nearest[t] = std::uint16_t(tree.search(train.data() + t * dims, options.beam));
        });
        const std::size_t nodes = std::size_t(2 * tree.leaves() - 1);
        std::vector<std::int64_t> sums(nodes * dims, 0), counts(nodes, 0);
        for (std::size_t t = 0; t < train_count; ++t) {
            const std::size_t node = std::size_t(tree.first_leaf()) + nearest[t];
            ++counts[node];
            for (int d = 0; d < dims; ++d) sums[node * dims + std::size_t(d)] += train[t * dims + std::size_t(d)];
        }
        for (std::size_t node = nodes; node-- > 0;) {
            if (node < std::size_t(tree.first_leaf()))
                for (const std::size_t child : {2 * node + 1, 2 * node + 2}) {
                    counts[node] += counts[child];
                    for (int d = 0; d < dims; ++d)
                        sums[node * dims + std::size_t(d)] += sums[child * dims + std::size_t(d)];
                }
            if (counts[node] > 0) store_mean(sums.data() + node * dims, counts[node], dims, tree.at(int(node)));
        }
    }

    CompressedSlab out;
    out.geometry = g;
    out.depth = slab.shared_depth();
    out.depth_origin = slab.depth_origin();
    out.codec = Codec::vq;
    out.block = b;
    out.codebook_size = tree.leaves();
    out.zstd_indices = options.zstd_indices;
    out.codebook.assign(tree.at(tree.first_leaf()), tree.at(tree.first_leaf()) + std::size_t(tree.leaves()) * dims);
    out.indices.resize(blocks);
    guided_for(pool, blocks, [&](std::size_t n, int) {
        std::array<std::uint8_t, max_vq_block_side * max_vq_block_side * max_vq_block_side * max_vq_block_side * 4> v;
        gather_block(slab, b, grid, n, v.data());
        out.indices[n] = std::uint16_t(tree.search(v.data(), options.beam));
    });
    return out;
}

void decode_vq(const CompressedSlab& slab, Slab& out, WorkerPool& pool, const std::string& source) {
    const SlabGeometry& g = slab.geometry;
    const VqBlockShape& b = slab.block;
    const BlockGrid grid(g, b);
    const std::size_t dims = std::size_t(b.samples()) * 4;
    if (slab.indices.size() != grid.count())
        fail("{}: vq indices: {} values, expected {}", source, slab.indices.size(), grid.count());
    if (slab.codebook_size < 1 || slab.codebook.size() != std::size_t(slab.codebook_size) * dims)
        fail("{}: vq codebook: {} bytes, expected {} codewords of {} bytes", source, slab.codebook.size(),
             slab.codebook_size, dims);
    // One item per ST block (bt x bs node images): items write disjoint node images.
    guided_for(pool, std::size_t(grid.bt) * grid.bs, [&](std::size_t item, int) {
        const int kt = int(item / grid.bs), is = int(item % grid.bs);
        for (int lv = 0; lv < grid.bv; ++lv)
            for (int ju = 0; ju < grid.bu; ++ju) {
                const std::size_t n = ((item * grid.bv) + lv) * grid.bu + ju;
                const std::uint16_t index = slab.indices[n];
                if (index >= slab.codebook_size)
                    fail("{}: vq indices: value {} at block {} is past the codebook ({} codewords)", source, index, n,
                         slab.codebook_size);
                const std::uint8_t* word = slab.codebook.data() + index * dims;
                for (int a = 0; a < b.bt; ++a) {
                    const int k = kt * b.bt + a;
                    for (int c = 0; c < b.bs; ++c) {
                        const int i = is * b.bs + c;
                        const std::uint8_t* src = word + std::size_t(a * b.bs + c) * b.bv * b.bu * 4;
                        if (k >= g.nt || i >= g.ns) continue;
                        Rgba8* image = out.mutable_node_image(i, k);
                        for (int e = 0; e < b.bv; ++e) {
                            const int l = lv * b.bv + e;
                            if (l >= g.nv) break;
                            const int w = std::min(b.bu, g.nu - ju * b.bu);
                            std::memcpy(image + std::size_t(l) * g.nu + ju * b.bu, src + std::size_t(e) * b.bu * 4,
                                        std::size_t(w) * 4);
                        }
                    }
                }
            }
    });
}

} // namespace lumigraph
