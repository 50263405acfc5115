// SPDX-License-Identifier: MIT
// Per-frame set-up of the image-order method.
#include "lumigraph/render/cpu/rt_frame.h"

namespace lumigraph::detail {

RtFrame make_rt_frame(const LightField& lf, const Camera& camera, Basis basis, std::uint32_t background) {
    RtFrame f;
    f.basis = basis;
    f.background = background;
    f.width = camera.width;
    f.height = camera.height;
    for (const Slab& slab : lf.slabs()) {
        SlabRaySetup s = make_slab_ray_setup(slab.geometry(), camera);
        s.texels = reinterpret_cast<const std::uint32_t*>(slab.samples());
        f.slabs.push_back(s);
    }
    return f;
}

} // namespace lumigraph::detail
