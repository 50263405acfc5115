// SPDX-License-Identifier: MIT
// The standard test views of one slab (benchmark_slab_geometry: UV and ST planes [-1, 1]^2) and of a box of
// six slabs (box_slab_geometries), each at the size a test asks for.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/lightfield/light_field.h"

#include <string>
#include <vector>

namespace lumigraph::test {

struct Size {
    int width = 0, height = 0;
};

Camera on_axis_view(Size s);  ///< the paper's benchmark view
Camera off_axis_view(Size s); ///< off-axis eye and target
Camera rolled_view(Size s);   ///< rolled up vector
Camera wide_view(Size s);     ///< wider than the slab: borders
Camera oblique_view(Size s);  ///< oblique, partly uncovered
/// A sheared film-plane camera: the film on the UV plane (its pixel centres a regular grid over `geometry`'s
/// UV extent, as a node camera's are), the eye off the slab's axis, so the frustum is sheared.
Camera film_plane_view(const SlabGeometry& geometry, Vec3 eye, Size s);

/// on_axis, off_axis, rolled, wide, oblique, in that order, of the five sizes given.
std::vector<Camera> standard_views(Size on_axis, Size off_axis, Size rolled, Size wide, Size oblique);

/// Views of a box of slabs: the front face (`s`), between +z and +x (`s`), a corner with three faces (h x h).
std::vector<Camera> box_views(Size s);

/// A camera with a name, for parameterised tests.
struct NamedView {
    std::string name;
    Camera camera;
};

/// Eyes of the benchmark slab (UV plane z = 0, ST plane z = 1) anywhere on its viewing side: between the planes, near
/// the UV plane, on the ST plane, beyond it, and between them looking sideways (48 x 40).
std::vector<NamedView> eye_anywhere_views();
/// Eyes inside the box of six slabs but outside the object (within 1 of its centre), between +z's planes (40 x 40).
std::vector<NamedView> inside_box_views();

} // namespace lumigraph::test
