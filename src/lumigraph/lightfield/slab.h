// SPDX-License-Identifier: MIT
// One two-plane slab: geometry in slab space and its RGBA8 samples L[t][s][v][u].
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/core/transform.h"
#include "lumigraph/lightfield/depth_origin.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lumigraph {

/// An axis-aligned rectangle [x0, x1] x [y0, y1] on one of the slab's planes (slab space).
struct Rect {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    bool operator==(const Rect&) const = default;
};

/// Limits on any slab, checked before allocation.
inline constexpr int max_st_nodes_per_axis = 4096;
inline constexpr int max_uv_samples_per_axis = 16384;
inline constexpr int max_slabs = 6;

/// Slab geometry (DESIGN.md 1). UV plane at z = 0, ST plane at z = st_z > 0; x along s and u, y along t and v.
/// ST nodes sit at the corners and inside: s_i = st.x0 + i * st.width() / (ns - 1).
/// UV samples sit at pixel centres: u_j = uv.x0 + (j + 0.5) * uv.width() / nu.
struct SlabGeometry {
    Rect st{-1, 1, -1, 1};
    Rect uv{-1, 1, -1, 1};
    double st_z = 1.0;
    int ns = 0, nt = 0; ///< ST nodes along s and t (>= 2)
    int nu = 0, nv = 0; ///< UV samples along u and v (>= 1)
    RigidTransform world_from_slab;

    std::size_t node_pixels() const { return std::size_t(nu) * nv; }
    std::size_t sample_count() const { return node_pixels() * ns * nt; }
    std::size_t sample_bytes() const { return sample_count() * sizeof(Rgba8); }
    /// Continuous node index sigma (tau) of slab-space s (t); nodes are at integers 0..ns-1.
    double sigma_of(double s) const { return (s - st.x0) / st.width() * (ns - 1); }
    double tau_of(double t) const { return (t - st.y0) / st.height() * (nt - 1); }
    /// Continuous sample index mu (nu) of slab-space u (v); sample centres are at integers 0..nu-1.
    double mu_of(double u) const { return (u - uv.x0) / uv.width() * nu - 0.5; }
    double nu_of(double v) const { return (v - uv.y0) / uv.height() * nv - 0.5; }
    /// Slab-space position of ST node (i, k) and of UV sample (j, l).
    Vec3 node_position(int i, int k) const {
        return {st.x0 + i * st.width() / (ns - 1), st.y0 + k * st.height() / (nt - 1), st_z};
    }
    Vec3 sample_position(int j, int l) const {
        return {uv.x0 + (j + 0.5) * uv.width() / nu, uv.y0 + (l + 0.5) * uv.height() / nv, 0.0};
    }
    /// Throws lumigraph::Error naming `source` and the field if anything is out of range or non-finite.
    void validate(const std::string& source) const;
    bool operator==(const SlabGeometry& o) const;
};

/// `world_camera` in the slab space of `g` (every method maps the camera into each slab once per frame).
Camera slab_camera(const SlabGeometry& g, const Camera& world_camera);

/// Throws lumigraph::Error naming `source` if the samples of all `slabs` together exceed this machine's
/// memory (each one alone may fit: validate() checks one slab).
void check_total_sample_memory(const std::vector<SlabGeometry>& slabs, const std::string& source);

/// S3TC blocks a slab's samples were decoded from, which a GPU can sample as they are: `block_bytes` 8 (BC1, RGBA
/// DXT1) or 16 (BC3, DXT5) per 4x4 texels, laid out [nt][ns][ceil(nv/4)][ceil(nu/4)] (compress/bc1_codec.h).
struct S3tcBlocks {
    int block_bytes = 0;
    std::shared_ptr<const std::vector<std::uint8_t>> bytes; ///< null: the samples came from no S3TC blocks
};

/// Geometry plus samples. Node image (i, k) is nv rows of nu RGBA8 samples, row 0 at v0, contiguous per node.
class Slab {
  public:
    /// A slab owning zeroed storage for its samples.
    static Slab allocate(const SlabGeometry& geometry);
    /// A slab holding only the node images where owned[k * ns + i] is non-zero (distributed rendering), zeroed for
    /// the caller to fill: the others all read one shared zero image. Storage: the owned images in node order, the
    /// zero image, then one UV row and share_padding_texels, so that a kernel's window past any image stays inside.
    static Slab share(const SlabGeometry& geometry, const std::vector<std::uint8_t>& owned);
    static constexpr std::size_t share_padding_texels = 64;
    /// A share slab over storage owned elsewhere (a sparse file mapping kept alive by `owner`): node image n at
    /// samples + n * node_pixels where owned[n] is non-zero, every other node at the zero image at zero_image_texel,
    /// which must be followed by one UV row and share_padding_texels of readable texels.
    static Slab share_view(const SlabGeometry& geometry, const std::vector<std::uint8_t>& owned, const Rgba8* samples,
                           std::size_t zero_image_texel, std::shared_ptr<const void> owner);
    /// A slab viewing samples owned elsewhere (e.g. a memory-mapped file kept alive by `owner`).
    static Slab view(const SlabGeometry& geometry, const Rgba8* samples, std::shared_ptr<const void> owner);

    const SlabGeometry& geometry() const { return m_geometry; }
    /// The dense samples L[t][s][v][u], or for a share slab its storage (index it through node_texel_offsets).
    const Rgba8* samples() const { return m_samples; }
    /// Share slabs: the texel offset of node image (i, k) in samples() at [k * ns + i]; null for dense slabs.
    const std::int64_t* node_texel_offsets() const { return m_node_offsets.empty() ? nullptr : m_node_offsets.data(); }
    /// Share slabs: the texel offset of the zero image every node that is not the share's reads; -1 otherwise.
    std::int64_t zero_image_texel() const { return m_zero_texel; }
    /// Texels samples() holds (with a share slab's padding): the extent of the texel offsets a kernel may read.
    std::size_t stored_texels() const { return m_stored_texels; }
    /// Bytes of samples this slab can make resident: the whole slab, or a share's owned node images and zero image
    /// (a mapped share's other pages are never read).
    std::size_t held_bytes() const { return m_held_texels * sizeof(Rgba8); }
    const Rgba8* node_image(int i, int k) const { return m_samples + node_offset(i, k); }
    /// Writable node image; only for slabs made by allocate().
    Rgba8* mutable_node_image(int i, int k);

    /// Optional depth map per node, laid out like the samples ([t][s][v][u], one float each): the slab-space z of the
    /// surface sample (j, l) of node (i, k) sees (UV plane z = 0, ST plane z = st_z), NaN where unknown. Copies of a
    /// slab share it.
    bool has_depth() const { return m_depth != nullptr; }
    const float* depth() const { return m_depth ? m_depth->data() : nullptr; }
    /// The depth map is always dense (sample_count() values), a share slab's too: not indexed by node_offset.
    const float* node_depth(int i, int k) const {
        return depth() + (std::size_t(k) * m_geometry.ns + i) * m_geometry.node_pixels();
    }
    const std::shared_ptr<const std::vector<float>>& shared_depth() const { return m_depth; }
    /// Where the depth map came from (unknown without one).
    DepthOrigin depth_origin() const { return m_depth ? m_depth_origin : DepthOrigin::unknown; }
    /// Attaches `depth` (sample_count() values, checked by validate_depth_values; `source` names it in errors) of
    /// `origin`; nullptr removes it.
    void set_depth(std::shared_ptr<const std::vector<float>> depth, DepthOrigin origin, const std::string& source);

    /// The S3TC blocks the samples were decoded from (gl uploads them instead of the samples); none for raw data.
    const S3tcBlocks& s3tc_blocks() const { return m_s3tc; }
    /// Attaches the blocks these samples are the decoding of; their size is the decoder's to check.
    void set_s3tc_blocks(S3tcBlocks blocks) { m_s3tc = std::move(blocks); }

  private:
    std::size_t node_offset(int i, int k) const {
        const std::size_t n = std::size_t(k) * m_geometry.ns + i;
        return m_node_offsets.empty() ? n * m_geometry.node_pixels() : std::size_t(m_node_offsets[n]);
    }

    SlabGeometry m_geometry;
    std::shared_ptr<const void> m_owner;
    const Rgba8* m_samples = nullptr;
    std::vector<std::int64_t> m_node_offsets; ///< share slabs only
    std::size_t m_stored_texels = 0;
    std::size_t m_held_texels = 0;
    std::int64_t m_zero_texel = -1;
    Rgba8* m_mutable = nullptr;
    std::shared_ptr<const std::vector<float>> m_depth;
    DepthOrigin m_depth_origin = DepthOrigin::unknown;
    S3tcBlocks m_s3tc;
};

/// Depth values a slab may hold: NaN (unknown) or finite with -max_depth_behind_uv * st_z <= z < st_z (a surface at
/// or beyond the ST plane cannot be seen from a node). Throws lumigraph::Error naming `source`, the sample and value.
inline constexpr double max_depth_behind_uv = 1e6;
void validate_depth_values(const SlabGeometry& geometry, const float* depth, std::size_t count,
                           const std::string& source);

} // namespace lumigraph
