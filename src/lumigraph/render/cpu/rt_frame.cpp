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
        if (const std::int64_t* offsets = slab.node_texel_offsets()) {
            const std::size_t nodes = std::size_t(slab.geometry().ns) * std::size_t(slab.geometry().nt);
            f.node_bases.emplace_back(offsets, offsets + nodes); // below 2^31: the renderers check stored_texels
            s.node_base = f.node_bases.back().data();
            s.zero_texel = std::int32_t(slab.zero_image_texel());
        }
        f.slabs.push_back(s);
    }
    return f;
}

} // namespace lumigraph::detail
