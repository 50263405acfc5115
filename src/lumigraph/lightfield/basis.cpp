// SPDX-License-Identifier: MIT
// ST basis function weights: the reference every method follows.
#include "lumigraph/lightfield/basis.h"

#include <algorithm>
#include <cmath>

namespace lumigraph {

std::optional<Basis> parse_basis(std::string_view name) {
    for (const Basis b : all_bases)
        if (name == basis_name(b)) return b;
    return std::nullopt;
}

std::string basis_names() {
    std::string names;
    for (const Basis b : all_bases) names += (names.empty() ? "" : ", ") + std::string(basis_name(b));
    return names;
}

const char* basis_name(Basis basis) {
    switch (basis) {
    case Basis::constant:
        return "constant";
    case Basis::linear:
        return "linear";
    case Basis::bilinear:
        return "bilinear";
    case Basis::cubic:
        return "cubic";
    }
    return "?";
}

namespace {

/// Cell index (clamped so that cell + 1 is a node) and the fraction within it.
inline void cell_of(float x, int n, int& cell, float& frac) {
    cell = std::clamp(int(std::floor(x)), 0, n - 2);
    frac = std::clamp(x - float(cell), 0.0f, 1.0f);
}

} // namespace

int st_weights(Basis basis, float sigma, float tau, int ns, int nt, NodeWeight* out) {
    switch (basis) {
    case Basis::constant: {
        out[0] = {std::clamp(int(std::floor(sigma + 0.5f)), 0, ns - 1),
                  std::clamp(int(std::floor(tau + 0.5f)), 0, nt - 1), 1.0f};
        return 1;
    }
    case Basis::linear: {
        int i, k;
        float fs, ft;
        cell_of(sigma, ns, i, fs);
        cell_of(tau, nt, k, ft);
        if (fs >= ft) {
            out[0] = {i, k, 1.0f - fs};
            out[1] = {i + 1, k, fs - ft};
        } else {
            out[0] = {i, k, 1.0f - ft};
            out[1] = {i, k + 1, ft - fs};
        }
        out[2] = {i + 1, k + 1, std::min(fs, ft)};
        return 3;
    }
    case Basis::bilinear: {
        int i, k;
        float fs, ft;
        cell_of(sigma, ns, i, fs);
        cell_of(tau, nt, k, ft);
        out[0] = {i, k, (1 - fs) * (1 - ft)};
        out[1] = {i + 1, k, fs * (1 - ft)};
        out[2] = {i, k + 1, (1 - fs) * ft};
        out[3] = {i + 1, k + 1, fs * ft};
        return 4;
    }
    case Basis::cubic: {
        int i, k;
        float fs, ft;
        cell_of(sigma, ns, i, fs);
        cell_of(tau, nt, k, ft);
        float ws[4], wt[4];
        cubic_bspline_weights(fs, ws);
        cubic_bspline_weights(ft, wt);
        int n = 0;
        for (int b = 0; b < 4; ++b)
            for (int a = 0; a < 4; ++a)
                out[n++] = {std::clamp(i - 1 + a, 0, ns - 1), std::clamp(k - 1 + b, 0, nt - 1), ws[a] * wt[b]};
        return 16;
    }
    }
    return 0;
}

} // namespace lumigraph
