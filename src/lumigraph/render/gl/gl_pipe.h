// SPDX-License-Identifier: MIT
// One pipe of the `gl` method: a GL context with its nodes, its texture cache and its read-back buffers.
#pragma once

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/cpu/depth_film.h"
#include "lumigraph/render/gl/egl_context.h"
#include "lumigraph/render/slab_ray_setup.h"
#include "lumigraph/render/tiled/gl_options.h"
#include "lumigraph/render/tiled/texel_stats.h"
#include "lumigraph/render/tiled/tile_cache.h"
#include "lumigraph/render/tiled/tile_layout.h"
#include "lumigraph/render/tiled/tile_pieces.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace lumigraph::detail {

/// A pipe's partial image of one frame, read back: RGBA sums (4 floats per pixel, row 0 at the bottom) and weight
/// sums (1 float per pixel), both multiples of 2^-12 so that pipes add exactly. `weight` null: the weight sums are the
/// colour's alpha (every sample opaque, so the alpha sums are 255 times them).
struct PartialImage {
    const float* color = nullptr;
    const float* weight = nullptr;
    /// The depth path's second pair (the front surface of a divided vote); its weights, and `weight`, are 255 times
    /// the nodes' weights. Null without depth.
    const float* front_color = nullptr;
    const float* front_weight = nullptr;
    int width = 0, height = 0;
};

/// Made, used and destroyed on one thread (its context is current there). Draws the pieces of the nodes it owns.
class GlPipe {
  public:
    /// `depth`: the depth path (--depth stored, FragmentVariant::depth); `layout` then has one tile a node image.
    GlPipe(const LightField& light_field, Basis basis, const GlOptions& options, const TileLayout& layout,
           const std::vector<std::vector<int>>& assignment, int pipe, bool opaque, bool depth);
    ~GlPipe();
    GlPipe(const GlPipe&) = delete;
    GlPipe& operator=(const GlPipe&) = delete;

    /// Draws `camera` (world space) into the accumulation targets and reads them back into the next of two pixel
    /// buffers; the returned partial stays valid until the call after next. Adds the frame's texel statistics.
    /// `weight_in_alpha` (the pipe made `opaque`): one target, the weight in its alpha. `film`: the frame's depth film
    /// (the depth path only, which needs it).
    PartialImage render(const Camera& camera, bool weight_in_alpha, TexelStats& stats, const DepthFilm* film);

  private:
    void resize(int width, int height);
    /// A linked fragment variant and its frame uniforms' locations.
    struct PieceProgram {
        unsigned id = 0;
        int slab_count = -1, r0 = -1, dx = -1, dy = -1, st_map = -1, uv_map = -1, grid = -1, tiles = -1, eye_sees = -1,
            texels = -1, aperture_scale = -1, lens_uv = -1, lens_node = -1, depths = -1, film_ray = -1, film_depth = -1,
            st_step = -1, uv_step = -1, depth_rule = -1;
    };
    /// The program for a frame with or without a lens and with the weight in alpha or apart (linked when first
    /// asked for).
    const PieceProgram& program(bool lens, bool weight_in_alpha);
    /// `setups`: make_slab_ray_setup of each slab for the frame's camera.
    void set_frame_uniforms(const PieceProgram& program, const std::vector<SlabRaySetup>& setups);
    /// The texels of `piece`'s tile texture in its node image: the tile's stored rectangle, or where the slab's S3TC
    /// blocks are uploaded, that rectangle widened to whole 4x4 blocks (clipped to the image).
    struct TextureRect {
        int x0 = 0, y0 = 0, width = 0, height = 0;
        int block_bytes = 0; ///< 0: RGBA8 samples; 8 or 16: the slab's BC1 or BC3 blocks
        std::int64_t bytes() const;
        /// (block bytes << 56 | width << 28 | height): what a slot's texture is allocated as.
        std::int64_t key() const;
    };
    TextureRect texture_rect(const TilePiece& piece) const;
    void upload(int slot, const TilePiece& piece, const TextureRect& rect);
    /// The depth path: the piece's depth map over `rect` into slot's depth texture, misses as gl_miss_depth.
    void upload_depth(int slot, const TilePiece& piece, const TextureRect& rect);

    const LightField& m_light_field;
    Basis m_basis;
    bool m_filtered = false; ///< GlOptions::texture_filter: normalised, linearly filtered textures
    bool m_opaque = false;   ///< every sample opaque: frames may carry the weight in alpha
    bool m_s3tc = false;     ///< filtered, GlOptions::s3tc_textures and a GL with S3TC: slabs' blocks are uploaded
    bool m_depth = false;    ///< the depth path
    const TileLayout& m_layout;
    const std::vector<std::vector<int>>& m_assignment;
    int m_pipe = 0;
    std::vector<SlabGeometry> m_geometries;
    EglContext m_context;
    TileCache m_cache;
    std::vector<unsigned> m_textures;         ///< one GL texture per cache slot
    std::vector<std::int64_t> m_texture_size; ///< (block bytes << 56 | w << 28 | h) allocated for each, 0 if none
    std::vector<std::uint8_t> m_staging;      ///< a tile's S3TC blocks, gathered row by row for upload
    std::vector<unsigned> m_depth_textures;   ///< the depth path: one R32F texture per cache slot
    std::vector<float> m_depth_staging;       ///< a depth map's texels, misses replaced
    /// [lens][weight in alpha]: the fragment variants, linked when first drawn; the depth path's one.
    PieceProgram m_programs[2][2], m_depth_program;
    unsigned m_vao = 0, m_vbo = 0, m_fbo = 0, m_color = 0, m_weight = 0;
    unsigned m_front_color = 0, m_front_weight = 0, m_film_ray = 0, m_film_depth = 0; ///< the depth path's
    unsigned m_pbo[2] = {0, 0};
    int m_next_pbo = 0;
    bool m_mapped[2] = {false, false};
    int m_width = 0, m_height = 0;
};

} // namespace lumigraph::detail
