// SPDX-License-Identifier: MIT
#include "light_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>

namespace lumigraph::test {

namespace {

std::uint8_t to8(double v) {
    return std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0)));
}

/// A light field of `geometries` whose node images `fill(g, i, k, image)` writes, slab by slab, node row by
/// node row.
template <class Fill> LightField fill_nodes(const std::vector<SlabGeometry>& geometries, Fill fill) {
    std::vector<Slab> slabs;
    for (const SlabGeometry& g : geometries) {
        Slab s = Slab::allocate(g);
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) fill(g, i, k, s.mutable_node_image(i, k));
        slabs.push_back(std::move(s));
    }
    return LightField(std::move(slabs));
}

} // namespace

LightField noise_light_field(const std::vector<SlabGeometry>& geometries, unsigned seed) {
    std::mt19937 rng(seed);
    return fill_nodes(geometries, [&](const SlabGeometry& g, int, int, Rgba8* img) {
        for (std::size_t p = 0; p < g.node_pixels(); ++p)
            img[p] = {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
    });
}

LightField smooth_light_field(const std::vector<SlabGeometry>& geometries) {
    return fill_nodes(geometries, [](const SlabGeometry& g, int i, int k, Rgba8* img) {
        const double su = 2.0 / g.uv.width(), sv = 2.0 / g.uv.height();
        const double ss = 2.0 / g.st.width(), st = 2.0 / g.st.height();
        const Vec3 n = g.node_position(i, k);
        for (int l = 0; l < g.nv; ++l)
            for (int j = 0; j < g.nu; ++j) {
                const Vec3 p = g.sample_position(j, l);
                const double u = p.x * su, v = p.y * sv, a = n.x * ss, b = n.y * st;
                auto f = [&](int ch) {
                    return 127.5 + 70 * std::sin(3.0 * u + 0.5 * a + ch) * std::cos(2.5 * v - 0.4 * b - 0.5 * ch) +
                           40 * std::sin(1.7 * (u + v) + 0.3 * a * b + 2 * ch);
                };
                img[std::size_t(l) * g.nu + j] = {to8(f(0)), to8(f(1)), to8(f(2)), 255};
            }
    });
}

LightField ramp_noise_light_field(const std::vector<SlabGeometry>& geometries, unsigned seed) {
    std::mt19937 rng(seed);
    return fill_nodes(geometries, [&](const SlabGeometry& g, int i, int k, Rgba8* img) {
        for (int l = 0; l < g.nv; ++l)
            for (int j = 0; j < g.nu; ++j) {
                auto ch = [&](int base) { return std::uint8_t(std::clamp(base + int(rng() % 64) - 32, 0, 255)); };
                // (The braced list fixes the order of the four draws: r, g, b, a.)
                img[l * g.nu + j] = {ch(j * 255 / g.nu), ch(l * 255 / g.nv), ch((i + k) * 255 / (g.ns + g.nt)),
                                     ch(128 + (i - k) * 8)};
            }
    });
}

std::uint8_t byte_pattern(std::size_t slab, std::size_t byte) {
    return std::uint8_t((byte * 2654435761u + slab * 97u) >> 7);
}

LightField byte_pattern_light_field(const std::vector<SlabGeometry>& geometries) {
    std::vector<Slab> slabs;
    for (std::size_t s = 0; s < geometries.size(); ++s) {
        Slab slab = Slab::allocate(geometries[s]);
        auto* bytes = reinterpret_cast<std::uint8_t*>(slab.mutable_node_image(0, 0));
        for (std::size_t b = 0; b < geometries[s].sample_bytes(); ++b) bytes[b] = byte_pattern(s, b);
        slabs.push_back(std::move(slab));
    }
    return LightField(std::move(slabs));
}

double uv_plane_texture(double u, double v, int ch) {
    return 127.5 + 100 * std::sin(2.0 * u + ch) * std::cos(1.5 * v - ch);
}

LightField uv_plane_light_field(const SlabGeometry& geometry) {
    return fill_nodes({geometry}, [](const SlabGeometry& g, int, int, Rgba8* img) {
        for (int l = 0; l < g.nv; ++l)
            for (int j = 0; j < g.nu; ++j) {
                const Vec3 p = g.sample_position(j, l);
                img[l * g.nu + j] = {to8(uv_plane_texture(p.x, p.y, 0)), to8(uv_plane_texture(p.x, p.y, 1)),
                                     to8(uv_plane_texture(p.x, p.y, 2)), 255};
            }
    });
}

PlaneError uv_plane_error(const Image& img, const Camera& c) {
    PlaneError e;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const Rgba8 p = img.at(x, y);
            if (p.a == 0) continue;
            const Vec3 r = c.ray_direction(x + 0.5, y + 0.5);
            const double lambda = -c.eye.z / r.z;
            const double u = c.eye.x + lambda * r.x, v = c.eye.y + lambda * r.y;
            if (std::abs(u) > 1 - 1.0 / 128 || std::abs(v) > 1 - 1.0 / 128) continue; // clamped edge half-texel
            ++e.checked;
            e.worst = std::max({e.worst, std::abs(p.r - int(std::lround(uv_plane_texture(u, v, 0)))),
                                std::abs(p.g - int(std::lround(uv_plane_texture(u, v, 1)))),
                                std::abs(p.b - int(std::lround(uv_plane_texture(u, v, 2))))});
        }
    return e;
}

LightField with_noisy_depth(const LightField& lf, float amplitude, unsigned seed) {
    std::vector<Slab> slabs = lf.slabs();
    for (std::size_t s = 0; s < slabs.size(); ++s) {
        if (!slabs[s].has_depth()) continue;
        std::vector<float> noisy(slabs[s].depth(), slabs[s].depth() + slabs[s].geometry().sample_count());
        std::mt19937 random(seed + unsigned(s));
        std::uniform_real_distribution<float> noise(-amplitude, amplitude);
        for (float& z : noisy)
            if (!std::isnan(z)) z += noise(random);
        // (The noise stands in for an estimate's errors.)
        slabs[s].set_depth(std::make_shared<const std::vector<float>>(std::move(noisy)), DepthOrigin::estimated,
                           "noisy");
    }
    return LightField(std::move(slabs));
}

} // namespace lumigraph::test
