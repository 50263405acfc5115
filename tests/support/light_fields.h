// SPDX-License-Identifier: MIT
// Test light fields: seeded noise, smooth parallax, ramps plus noise, a byte pattern, and the analytic plane
// on the UV plane with its oracle. Each maker gives the same samples for the same arguments on every run.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/light_field.h"

#include <cstdint>
#include <vector>

namespace lumigraph::test {

/// Node images of seeded noise (every channel, alpha included, independent): any indexing mistake shows.
LightField noise_light_field(const std::vector<SlabGeometry>& geometries, unsigned seed);

/// Node images of low-frequency sines whose phase moves with the node (a smooth parallax), opaque (alpha
/// 255).
LightField smooth_light_field(const std::vector<SlabGeometry>& geometries);

/// Node images of smooth colour ramps plus seeded noise (alpha too): texture detail that any indexing mistake
/// shows.
LightField ramp_noise_light_field(const std::vector<SlabGeometry>& geometries, unsigned seed);

/// Sample byte b of slab s is a hash of (s, b): neighbours differ on every axis and channel (for exact round
/// trips).
std::uint8_t byte_pattern(std::size_t slab, std::size_t byte);
LightField byte_pattern_light_field(const std::vector<SlabGeometry>& geometries);

/// The texture of the analytic plane: channel `ch` (0..2) at (u, v) on the UV plane, in [27.5, 227.5].
double uv_plane_texture(double u, double v, int ch);

/// One slab whose every node sees uv_plane_texture on the UV plane (opaque): the light field of that plane is
/// exact, any eye ray's colour is the texture at its UV point.
LightField uv_plane_light_field(const SlabGeometry& geometry);

/// `lf` with uniform noise in [-amplitude, amplitude] added to every known sample of each slab's depth maps (NaN misses
/// kept), as estimated maps are noisy; slab s's noise from seed + s. Slabs without depth maps stay so.
LightField with_noisy_depth(const LightField& lf, float amplitude, unsigned seed);

/// How far an image of uv_plane_light_field(benchmark_slab_geometry(.., .., 128, 128)) is from the texture.
struct PlaneError {
    int worst = 0;   ///< largest RGB difference from the texture, in levels
    int checked = 0; ///< covered pixels compared (the clamped edge half-texel of the UV plane is left out)
};
PlaneError uv_plane_error(const Image& image, const Camera& camera);

} // namespace lumigraph::test
