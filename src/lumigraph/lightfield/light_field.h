// SPDX-License-Identifier: MIT
// A light field: 1 to 6 slabs, each with its own world_from_slab, and the rule that picks a slab for a ray.
#pragma once

#include "lumigraph/lightfield/slab.h"

#include <optional>
#include <vector>

namespace lumigraph {

class LightField {
  public:
    LightField() = default;
    explicit LightField(std::vector<Slab> slabs);

    const std::vector<Slab>& slabs() const { return m_slabs; }
    int slab_count() const { return int(m_slabs.size()); }
    /// Whether some slab holds depth maps (what --depth stored needs).
    bool has_depth_maps() const {
        for (const Slab& s : m_slabs)
            if (s.has_depth()) return true;
        return false;
    }
    /// The origin of the depth maps: the slabs' own where every slab with depth maps says the same, else unknown.
    DepthOrigin depth_origin() const {
        std::optional<DepthOrigin> common;
        for (const Slab& s : m_slabs)
            if (s.has_depth()) {
                if (common && *common != s.depth_origin()) return DepthOrigin::unknown;
                common = s.depth_origin();
            }
        return common.value_or(DepthOrigin::unknown);
    }
    const Slab& slab(int i) const { return m_slabs[i]; }
    std::size_t sample_bytes() const;

  private:
    std::vector<Slab> m_slabs;
};

/// The benchmark slab of the paper's Table 1: UV [-1,1]^2 at z = 0, ST [-1,1]^2 at z = 1, world = slab space.
SlabGeometry benchmark_slab_geometry(int ns, int nt, int nu, int nv);

/// The geometry of `count` (1..6) slabs around an object inside [-1,1]^2 x [-1,0.8]: count 1 is the benchmark slab;
/// more slabs face +z, -z, +x, -x, +y, -y in that order, each with its UV plane ([-1.6,1.6]^2) through the
/// object's centre (0,0,-0.1) and its ST plane ([-5.2,5.2]^2) 2.5 out.
std::vector<SlabGeometry> box_slab_geometries(int count, int ns, int nt, int nu, int nv);

} // namespace lumigraph
