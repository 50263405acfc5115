// SPDX-License-Identifier: MIT
// Small conversions between Python values and the library's geometry types.
#pragma once

#include "lumigraph/core/vec.h"

#include <pybind11/pybind11.h>

#include <array>

namespace lumigraph::python {

/// A point or vector as Python passes it: any sequence of three numbers (tuple, list, numpy array).
using Vec3In = std::array<double, 3>;

inline Vec3 vec3(const Vec3In& v) {
    return {v[0], v[1], v[2]};
}
/// Returned as a tuple (x, y, z).
inline pybind11::tuple vec3_out(const Vec3& v) {
    return pybind11::make_tuple(v.x, v.y, v.z);
}

} // namespace lumigraph::python
