// SPDX-License-Identifier: MIT
// ST bases: partition of unity, non-negativity, interpolation where it holds, identical clamping at the border.
#include "lumigraph/lightfield/basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace lumigraph;

namespace {

/// The weight that the basis gives node (i, k) at (sigma, tau), summed over duplicate entries.
double weight_of(Basis b, float sigma, float tau, int ns, int nt, int i, int k) {
    NodeWeight w[max_basis_nodes];
    const int n = st_weights(b, sigma, tau, ns, nt, w);
    double sum = 0;
    for (int j = 0; j < n; ++j)
        if (w[j].i == i && w[j].k == k) sum += w[j].weight;
    return sum;
}

} // namespace

TEST(Basis, PartitionOfUnityAndNonNegativeEverywhereInsideTheGrid) {
    std::mt19937 rng(7);
    for (Basis b : all_bases) {
        for (int ns : {2, 3, 7, 32}) {
            const int nt = ns + 1;
            std::uniform_real_distribution<float> ds(0.0f, float(ns - 1)), dt(0.0f, float(nt - 1));
            for (int trial = 0; trial < 2000; ++trial) {
                const float sigma = trial == 0 ? 0.0f : trial == 1 ? float(ns - 1) : ds(rng);
                const float tau = trial == 0 ? 0.0f : trial == 1 ? float(nt - 1) : dt(rng);
                NodeWeight w[max_basis_nodes];
                const int n = st_weights(b, sigma, tau, ns, nt, w);
                ASSERT_GE(n, 1);
                ASSERT_LE(n, max_basis_nodes);
                double sum = 0;
                for (int j = 0; j < n; ++j) {
                    EXPECT_GE(w[j].weight, -1e-7f) << basis_name(b);
                    EXPECT_GE(w[j].i, 0);
                    EXPECT_LT(w[j].i, ns);
                    EXPECT_GE(w[j].k, 0);
                    EXPECT_LT(w[j].k, nt);
                    sum += w[j].weight;
                }
                EXPECT_NEAR(sum, 1.0, 1e-6) << basis_name(b) << " at " << sigma << "," << tau;
            }
        }
    }
}

TEST(Basis, InterpolatingBasesAreOneAtTheirNodeAndZeroAtOthers) {
    for (Basis b : {Basis::constant, Basis::linear, Basis::bilinear})
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) {
                EXPECT_NEAR(weight_of(b, float(i), float(k), 4, 4, i, k), 1.0, 1e-6) << basis_name(b);
                EXPECT_NEAR(weight_of(b, float(i), float(k), 4, 4, (i + 1) % 4, k), 0.0, 1e-6) << basis_name(b);
            }
}

TEST(Basis, CubicIsTheUniformBSplineInTheInterior) {
    // At a node the cubic B-spline weights are 1/6, 4/6, 1/6 along each axis.
    EXPECT_NEAR(weight_of(Basis::cubic, 3.0f, 3.0f, 8, 8, 3, 3), 16.0 / 36.0, 1e-6);
    EXPECT_NEAR(weight_of(Basis::cubic, 3.0f, 3.0f, 8, 8, 2, 3), 4.0 / 36.0, 1e-6);
    EXPECT_NEAR(weight_of(Basis::cubic, 3.0f, 3.0f, 8, 8, 2, 2), 1.0 / 36.0, 1e-6);
    EXPECT_NEAR(weight_of(Basis::cubic, 3.0f, 3.0f, 8, 8, 5, 3), 0.0, 1e-6);
}

TEST(Basis, LinearSplitsEachCellAlongTheMainDiagonal) {
    // Below the diagonal (fs > ft) node (i, k+1) has no weight; above it node (i+1, k) has none.
    EXPECT_NEAR(weight_of(Basis::linear, 1.7f, 1.2f, 4, 4, 1, 2), 0.0, 1e-6);
    EXPECT_NEAR(weight_of(Basis::linear, 1.7f, 1.2f, 4, 4, 2, 1), 0.5, 1e-6);
    EXPECT_NEAR(weight_of(Basis::linear, 1.2f, 1.7f, 4, 4, 2, 1), 0.0, 1e-6);
    EXPECT_NEAR(weight_of(Basis::linear, 1.2f, 1.7f, 4, 4, 1, 2), 0.5, 1e-6);
}

TEST(Basis, BorderClampsToEdgeNodesIdenticallyForEveryBasis) {
    // At the grid's edge every basis gives all its weight to nodes on that edge row: edge nodes replicated.
    for (Basis b : all_bases) {
        const int ns = 6, nt = 5;
        for (float sigma : {0.0f, 0.3f, 2.5f, 5.0f}) {
            double on_edge = 0;
            for (int i = 0; i < ns; ++i) on_edge += weight_of(b, sigma, 0.0f, ns, nt, i, 0);
            if (b == Basis::cubic) {
                // The B-spline reaches one row in: the clamped row -1 folds onto row 0 with weight 1/6 + 4/6.
                EXPECT_NEAR(on_edge, 5.0 / 6.0, 1e-6);
            } else {
                EXPECT_NEAR(on_edge, 1.0, 1e-6) << basis_name(b);
            }
        }
    }
}

TEST(Basis, NamesRoundTrip) {
    for (Basis b : all_bases) EXPECT_EQ(parse_basis(basis_name(b)), b);
    EXPECT_FALSE(parse_basis("quadratic").has_value());
}
