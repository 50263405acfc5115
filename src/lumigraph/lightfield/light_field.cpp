// SPDX-License-Identifier: MIT
// Light fields of several slabs and the standard slab layouts.
#include "lumigraph/lightfield/light_field.h"

#include "lumigraph/core/error.h"

namespace lumigraph {

LightField::LightField(std::vector<Slab> slabs) : m_slabs(std::move(slabs)) {
    if (m_slabs.empty() || int(m_slabs.size()) > max_slabs)
        fail("light field: {} slabs, expected 1..{}", m_slabs.size(), max_slabs);
}

std::size_t LightField::sample_bytes() const {
    std::size_t n = 0;
    for (const Slab& s : m_slabs) n += s.geometry().sample_bytes();
    return n;
}

SlabGeometry benchmark_slab_geometry(int ns, int nt, int nu, int nv) {
    SlabGeometry g;
    g.st = {-1, 1, -1, 1};
    g.uv = {-1, 1, -1, 1};
    g.st_z = 1.0;
    g.ns = ns;
    g.nt = nt;
    g.nu = nu;
    g.nv = nv;
    return g;
}

std::vector<SlabGeometry> box_slab_geometries(int count, int ns, int nt, int nu, int nv) {
    if (count < 1 || count > max_slabs) fail("box of slabs: {} slabs, expected 1..{}", count, max_slabs);
    if (count == 1) return {benchmark_slab_geometry(ns, nt, nu, nv)};
    // Each face: slab z along the outward normal, UV plane through the object's centre, ST plane 2.5 out. The ST
    // square reaches every ray through the UV square up to 54.8 degrees off its normal (tan = sqrt 2: the cube's
    // diagonal), so six faces together cover every direction.
    const Vec3 centre{0, 0, -0.1};
    struct Face {
        Vec3 x, y, z;
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},   {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
        {{0, -1, 0}, {0, 0, 1}, {-1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}},
    };
    std::vector<SlabGeometry> out;
    for (int i = 0; i < count; ++i) {
        SlabGeometry g = benchmark_slab_geometry(ns, nt, nu, nv);
        g.uv = {-1.6, 1.6, -1.6, 1.6};
        g.st = {-5.2, 5.2, -5.2, 5.2};
        g.st_z = 2.5;
        g.world_from_slab = RigidTransform::from_axes(faces[i].x, faces[i].y, faces[i].z, centre);
        out.push_back(g);
    }
    return out;
}

} // namespace lumigraph
