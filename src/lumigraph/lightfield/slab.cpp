// SPDX-License-Identifier: MIT
// Slab geometry validation and sample storage.
#include "lumigraph/lightfield/slab.h"

#include "lumigraph/core/error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <unistd.h>

namespace lumigraph {
namespace {

void check_rect(const Rect& r, const std::string& source, const char* name) {
    if (!std::isfinite(r.x0) || !std::isfinite(r.x1) || !std::isfinite(r.y0) || !std::isfinite(r.y1))
        fail("{}: {} extent is not finite", source, name);
    if (!(r.x1 > r.x0) || !(r.y1 > r.y0))
        fail("{}: {} extent [{}, {}] x [{}, {}] is empty or reversed", source, name, r.x0, r.x1, r.y0, r.y1);
}

void check_count(int n, int lo, int hi, const std::string& source, const char* name) {
    if (n < lo || n > hi) fail("{}: {} = {} is outside {}..{}", source, name, n, lo, hi);
}

std::size_t physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? std::size_t(pages) * std::size_t(page) : std::size_t(1) << 40;
}

} // namespace

void SlabGeometry::validate(const std::string& source) const {
    check_rect(st, source, "ST");
    check_rect(uv, source, "UV");
    if (!std::isfinite(st_z) || !(st_z > 0))
        fail("{}: ST plane distance st_z = {} must be finite and > 0", source, st_z);
    check_count(ns, 2, max_st_nodes_per_axis, source, "ST nodes along s");
    check_count(nt, 2, max_st_nodes_per_axis, source, "ST nodes along t");
    check_count(nu, 1, max_uv_samples_per_axis, source, "UV samples along u");
    check_count(nv, 1, max_uv_samples_per_axis, source, "UV samples along v");
    if (!world_from_slab.is_finite()) fail("{}: world_from_slab is not finite", source);
    if (world_from_slab.rotation_error() > 1e-6)
        fail("{}: world_from_slab is not a rigid transform (rotation error {:.3g})", source,
             world_from_slab.rotation_error());
    const std::size_t limit = physical_memory_bytes();
    if (sample_bytes() > limit)
        fail("{}: {}x{}x{}x{} samples need {} bytes, more than this machine's memory ({} bytes)", source, ns, nt, nu,
             nv, sample_bytes(), limit);
}

void check_total_sample_memory(const std::vector<SlabGeometry>& slabs, const std::string& source) {
    std::size_t total = 0;
    for (const SlabGeometry& g : slabs) total += g.sample_bytes(); // each is below physical memory: no overflow
    const std::size_t limit = physical_memory_bytes();
    if (total > limit)
        fail("{}: {} slab(s) of samples need {} bytes in all, more than this machine's memory ({} bytes)", source,
             slabs.size(), total, limit);
}

bool SlabGeometry::operator==(const SlabGeometry& o) const {
    return st == o.st && uv == o.uv && st_z == o.st_z && ns == o.ns && nt == o.nt && nu == o.nu && nv == o.nv &&
           world_from_slab.to_matrix() == o.world_from_slab.to_matrix();
}

Slab Slab::allocate(const SlabGeometry& geometry) {
    geometry.validate("slab");
    auto storage = std::shared_ptr<Rgba8[]>(new Rgba8[geometry.sample_count()]());
    Slab s;
    s.m_geometry = geometry;
    s.m_mutable = storage.get();
    s.m_samples = storage.get();
    s.m_owner = std::shared_ptr<const void>(storage, storage.get());
    s.m_stored_texels = s.m_held_texels = geometry.sample_count();
    return s;
}

Slab Slab::share(const SlabGeometry& geometry, const std::vector<std::uint8_t>& owned) {
    geometry.validate("slab");
    const std::size_t nodes = std::size_t(geometry.ns) * std::size_t(geometry.nt), pixels = geometry.node_pixels();
    if (owned.size() != nodes) fail("slab: a node share of {} nodes for a slab of {}", owned.size(), nodes);
    Slab s;
    s.m_geometry = geometry;
    s.m_node_offsets.resize(nodes);
    std::size_t held = 0;
    for (std::size_t n = 0; n < nodes; ++n)
        if (owned[n]) s.m_node_offsets[n] = std::int64_t(held++ * pixels);
    s.m_zero_texel = std::int64_t(held * pixels);
    for (std::size_t n = 0; n < nodes; ++n)
        if (!owned[n]) s.m_node_offsets[n] = s.m_zero_texel;
    s.m_stored_texels = s.m_held_texels = (held + 1) * pixels + std::size_t(geometry.nu) + share_padding_texels;
    auto storage = std::shared_ptr<Rgba8[]>(new Rgba8[s.m_stored_texels]());
    s.m_mutable = storage.get();
    s.m_samples = storage.get();
    s.m_owner = std::shared_ptr<const void>(storage, storage.get());
    return s;
}

Slab Slab::share_view(const SlabGeometry& geometry, const std::vector<std::uint8_t>& owned, const Rgba8* samples,
                      std::size_t zero_image_texel, std::shared_ptr<const void> owner) {
    geometry.validate("slab");
    const std::size_t nodes = std::size_t(geometry.ns) * std::size_t(geometry.nt), pixels = geometry.node_pixels();
    if (owned.size() != nodes) fail("slab: a node share of {} nodes for a slab of {}", owned.size(), nodes);
    LUMIGRAPH_CHECK(zero_image_texel >= geometry.sample_count());
    Slab s;
    s.m_geometry = geometry;
    s.m_samples = samples;
    s.m_owner = std::move(owner);
    s.m_node_offsets.resize(nodes);
    s.m_zero_texel = std::int64_t(zero_image_texel);
    std::size_t held = 1; // the zero image
    for (std::size_t n = 0; n < nodes; ++n) {
        s.m_node_offsets[n] = std::int64_t(owned[n] ? n * pixels : zero_image_texel);
        held += owned[n] ? 1 : 0;
    }
    s.m_stored_texels = zero_image_texel + pixels + std::size_t(geometry.nu) + share_padding_texels;
    s.m_held_texels = held * pixels + std::size_t(geometry.nu) + share_padding_texels;
    return s;
}

Slab Slab::view(const SlabGeometry& geometry, const Rgba8* samples, std::shared_ptr<const void> owner) {
    Slab s;
    s.m_geometry = geometry;
    s.m_samples = samples;
    s.m_owner = std::move(owner);
    s.m_stored_texels = s.m_held_texels = geometry.sample_count();
    return s;
}

Rgba8* Slab::mutable_node_image(int i, int k) {
    LUMIGRAPH_CHECK(m_mutable != nullptr);
    return m_mutable + node_offset(i, k);
}

Camera slab_camera(const SlabGeometry& g, const Camera& world_camera) {
    return world_camera.transformed(g.world_from_slab.inverse());
}

void Slab::set_depth(std::shared_ptr<const std::vector<float>> depth, DepthOrigin origin, const std::string& source) {
    if (depth) {
        if (depth->size() != m_geometry.sample_count())
            fail("{}: depth map holds {} values, expected {} (one per sample)", source, depth->size(),
                 m_geometry.sample_count());
        validate_depth_values(m_geometry, depth->data(), depth->size(), source);
    }
    m_depth = std::move(depth);
    m_depth_origin = m_depth ? origin : DepthOrigin::unknown;
}

void validate_depth_values(const SlabGeometry& g, const float* depth, std::size_t count, const std::string& source) {
    const double lo = -max_depth_behind_uv * g.st_z;
    for (std::size_t n = 0; n < count; ++n) {
        const float z = depth[n];
        if (std::isnan(z)) continue;
        if (!std::isfinite(z) || !(z >= lo) || !(z < g.st_z)) {
            const std::size_t pixel = n % g.node_pixels(), node = n / g.node_pixels();
            fail("{}: depth of node (s {}, t {}) sample (u {}, v {}) is {}, expected NaN (unknown) or a finite z in "
                 "[{}, {}) (slab space, ST plane at z = {})",
                 source, node % std::size_t(g.ns), node / std::size_t(g.ns), pixel % std::size_t(g.nu),
                 pixel / std::size_t(g.nu), z, lo, g.st_z, g.st_z);
        }
    }
}

} // namespace lumigraph
