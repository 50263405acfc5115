// SPDX-License-Identifier: MIT
// Ground-truth rendering: one ray per pixel centre, rows handed out by a guided queue.
#include "lumigraph/synth/truth.h"

#include "lumigraph/core/interrupt.h"
#include "lumigraph/parallel/guided_for.h"

#include <fmt/format.h>

namespace lumigraph {

Image render_truth(const Scene& scene, const Camera& camera, WorkerPool& pool) {
    camera.validate("truth camera");
    Image image(camera.width, camera.height);
    guided_for(pool, std::size_t(camera.height), [&](std::size_t y, int) {
        if (interrupt_requested()) return false; // stop at the next row
        Rgba8* row = image.row(int(y));
        for (int x = 0; x < camera.width; ++x)
            row[x] = scene.trace(camera.eye, camera.ray_direction(x + 0.5, double(y) + 0.5));
        return true;
    });
    throw_if_interrupted(
        fmt::format("tracing of a {}x{} frame stopped; nothing written for it", camera.width, camera.height));
    return image;
}

} // namespace lumigraph
