// SPDX-License-Identifier: MIT
// One pipe of the `gl` method: cache-ordered draws of basis-function pieces, additive float targets, PBO read-back.
#include "lumigraph/render/gl/gl_pipe.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/core/error.h"
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/gl/gl_program.h"
#include "lumigraph/render/gl/shaders.h"
#include "lumigraph/render/slab_ray_setup.h"
#include "lumigraph/render/slab_rule.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

namespace lumigraph::detail {

namespace {

/// One vertex of a piece: clip-space position and the piece's flat integers.
struct PieceVertex {
    float clip[4];
    GLint piece[4];   ///< slab, i, k, 0
    GLint tile[4];    ///< tx, ty, stored x0, stored y0
    float ray[4];     ///< sigma, tau, mu, nu of the ray through the vertex
    float lookup[2];  ///< the node's UV lookup there: mu, nu, moved by the lens
    float texture[2]; ///< the lookup as normalised coordinates of the piece's tile texture
};

/// The continuous indices of the rays through points of one slab's ST plane (or, for an eye on or below it, its UV
/// plane) and node (i, k)'s UV lookup along them: affine in the point's (sigma, tau) (or (mu, nu)), so the pipeline
/// interpolates them across a piece.
struct VertexIndices {
    double eye[3] = {}, st_z = 0, mu_a = 0, mu_b = 0, nu_a = 0, nu_b = 0;
    double st_x0 = 0, st_dx = 0, st_y0 = 0, st_dy = 0;
    SlabRaySetup lens;

    VertexIndices(const SlabGeometry& g, const Camera& world_camera, const SlabRaySetup& setup) : lens(setup) {
        const Camera c = slab_camera(g, world_camera);
        for (int a = 0; a < 3; ++a) eye[a] = c.eye[a];
        st_z = g.st_z;
        const double mu_scale = g.nu / g.uv.width(), nu_scale = g.nv / g.uv.height();
        mu_a = (c.eye.x - g.uv.x0) * mu_scale - 0.5;
        mu_b = -c.eye.z * mu_scale;
        nu_a = (c.eye.y - g.uv.y0) * nu_scale - 0.5;
        nu_b = -c.eye.z * nu_scale;
        st_x0 = g.st.x0, st_dx = g.st.width() / (g.ns - 1), st_y0 = g.st.y0, st_dy = g.st.height() / (g.nt - 1);
    }
    /// sigma, tau, mu, nu at ST index (sigma, tau), and node (i, k)'s lookup (mu, nu).
    void at(double sigma, double tau, int i, int k, float ray[4], float lookup[2]) const {
        const double rz = st_z - eye[2];
        const double q = (st_x0 + sigma * st_dx - eye[0]) / rz, p = (st_y0 + tau * st_dy - eye[1]) / rz;
        ray[0] = float(sigma), ray[1] = float(tau);
        uv_at(q, p, i, k, ray, lookup);
    }
    /// The same at UV index (mu, nu) of the ray's own UV point.
    void at_uv(double mu, double nu, int i, int k, float ray[4], float lookup[2]) const {
        const double q = (mu - mu_a) / mu_b, p = (nu - nu_a) / nu_b;
        const double rz = st_z - eye[2];
        ray[0] = float((eye[0] + rz * q - st_x0) / st_dx), ray[1] = float((eye[1] + rz * p - st_y0) / st_dy);
        uv_at(q, p, i, k, ray, lookup);
    }
    /// mu, nu and the lookup of the ray with q = R.x / R.z, p = R.y / R.z.
    void uv_at(double q, double p, int i, int k, float ray[4], float lookup[2]) const {
        const double mu = mu_a + mu_b * q, nu = nu_a + nu_b * p;
        ray[2] = float(mu), ray[3] = float(nu);
        lookup[0] = float(mu), lookup[1] = float(nu);
        if (lens.lens) {
            lookup[0] = float(lens.lens_mu_a + lens.lens_mu_b * mu + double(lens.lens_mu_node) * i);
            lookup[1] = float(lens.lens_nu_a + lens.lens_nu_b * nu + double(lens.lens_nu_node) * k);
        }
    }
};

/// Slab space -> clip space of a camera in slab space: P - E = b X + c Y + a (F - E), pixel (b/a, c/a); clip
/// (2b/W - a, 2c/H - a, a - 2 near, a) keeps only points at least `near` film distances in front of the eye.
struct Projection {
    double inv[3][3];
    Vec3 eye;
    double width, height;
    static constexpr double near = 1e-6;

    explicit Projection(const Camera& c) : eye(c.eye), width(c.width), height(c.height) {
        const Vec3 cols[3] = {c.film_x, c.film_y, c.film_origin - c.eye};
        const double m[3][3] = {
            {cols[0].x, cols[1].x, cols[2].x}, {cols[0].y, cols[1].y, cols[2].y}, {cols[0].z, cols[1].z, cols[2].z}};
        const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) {
                const int r1 = (col + 1) % 3, r2 = (col + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
                inv[r][col] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
            }
    }
    std::array<float, 4> clip(const Vec3& p) const {
        const Vec3 d = p - eye;
        const double b = inv[0][0] * d.x + inv[0][1] * d.y + inv[0][2] * d.z;
        const double c = inv[1][0] * d.x + inv[1][1] * d.y + inv[1][2] * d.z;
        const double a = inv[2][0] * d.x + inv[2][1] * d.y + inv[2][2] * d.z;
        return {float(2 * b / width - a), float(2 * c / height - a), float(a - 2 * near), float(a)};
    }
};

} // namespace

GlPipe::GlPipe(const LightField& light_field, Basis basis, const GlOptions& options, const TileLayout& layout,
               const std::vector<std::vector<int>>& assignment, int pipe, bool opaque, bool depth)
    : m_light_field(light_field), m_basis(basis), m_filtered(options.texture_filter), m_opaque(opaque), m_depth(depth),
      m_layout(layout), m_assignment(assignment), m_pipe(pipe),
      // The cache counts a tile's RGBA8 bytes and texture; the depth path keeps as many bytes again and a second
      // texture per slot in its depth maps (R32F).
      m_cache(layout.tile_count(), options.cache_mb * 1024 * 1024 / (depth ? 2 : 1),
              depth ? std::max(options.max_texture_objects / 2, 1) : options.max_texture_objects,
              layout.largest_tile_bytes()) {
    for (const Slab& s : light_field.slabs()) m_geometries.push_back(s.geometry());
    m_context.make_current();
    // (The depth path fetches texels itself: from the samples, as rt reads them, never the GL's own S3TC decoding.)
    m_s3tc =
        m_filtered && !m_depth && options.s3tc_textures && epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc");
    m_textures.assign(std::size_t(m_cache.slot_count()), 0);
    m_texture_size.assign(m_textures.size(), 0);
    glGenTextures(GLsizei(m_textures.size()), m_textures.data());
    if (m_depth) {
        m_depth_textures.assign(m_textures.size(), 0);
        glGenTextures(GLsizei(m_depth_textures.size()), m_depth_textures.data());
    }

    glGenVertexArrays(1, &m_vao);
    glGenBuffers(1, &m_vbo);
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(PieceVertex),
                          reinterpret_cast<void*>(offsetof(PieceVertex, clip)));
    glEnableVertexAttribArray(1);
    glVertexAttribIPointer(1, 4, GL_INT, sizeof(PieceVertex), reinterpret_cast<void*>(offsetof(PieceVertex, piece)));
    glEnableVertexAttribArray(2);
    glVertexAttribIPointer(2, 4, GL_INT, sizeof(PieceVertex), reinterpret_cast<void*>(offsetof(PieceVertex, tile)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(PieceVertex),
                          reinterpret_cast<void*>(offsetof(PieceVertex, ray)));
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(4, 2, GL_FLOAT, GL_FALSE, sizeof(PieceVertex),
                          reinterpret_cast<void*>(offsetof(PieceVertex, lookup)));
    glEnableVertexAttribArray(5);
    glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, sizeof(PieceVertex),
                          reinterpret_cast<void*>(offsetof(PieceVertex, texture)));
    glGenFramebuffers(1, &m_fbo);
    glGenBuffers(2, m_pbo);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

GlPipe::~GlPipe() {
    for (int b = 0; b < 2; ++b)
        if (m_mapped[b]) {
            glBindBuffer(GL_PIXEL_PACK_BUFFER, m_pbo[b]);
            glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
        }
    glDeleteBuffers(2, m_pbo);
    glDeleteTextures(GLsizei(m_textures.size()), m_textures.data());
    if (!m_depth_textures.empty()) glDeleteTextures(GLsizei(m_depth_textures.size()), m_depth_textures.data());
    const unsigned targets[6] = {m_color, m_weight, m_front_color, m_front_weight, m_film_ray, m_film_depth};
    glDeleteTextures(6, targets);
    glDeleteFramebuffers(1, &m_fbo);
    glDeleteBuffers(1, &m_vbo);
    glDeleteVertexArrays(1, &m_vao);
    for (const auto& lens : m_programs)
        for (const PieceProgram& program : lens)
            if (program.id) glDeleteProgram(program.id);
    if (m_depth_program.id) glDeleteProgram(m_depth_program.id);
    m_context.release_current();
}

void GlPipe::resize(int width, int height) {
    if (width == m_width && height == m_height) return;
    m_width = width;
    m_height = height;
    auto remake = [&](unsigned& texture, GLenum format) {
        glDeleteTextures(1, &texture);
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexStorage2D(GL_TEXTURE_2D, 1, format, width, height);
    };
    remake(m_color, GL_RGBA32F);
    remake(m_weight, GL_R32F);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, m_color, 0);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, m_weight, 0);
    if (m_depth) {
        // The front surface's pair, and the film's rays and depths read by every fragment.
        remake(m_front_color, GL_RGBA32F);
        remake(m_front_weight, GL_R32F);
        remake(m_film_ray, GL_RGBA32F);
        remake(m_film_depth, GL_RGBA32F);
        glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, m_front_color, 0);
        glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT3, m_front_weight, 0);
    }
    const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
    glDrawBuffers(m_depth ? 4 : 2, buffers);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        fail("gl: the float accumulation framebuffer ({}x{}) is incomplete", width, height);
    const GLsizeiptr bytes = GLsizeiptr(width) * height * (m_depth ? 10 : 5) * GLsizeiptr(sizeof(float));
    for (int b = 0; b < 2; ++b) {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, m_pbo[b]);
        if (m_mapped[b]) glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
        m_mapped[b] = false;
        glBufferData(GL_PIXEL_PACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    }
}

const GlPipe::PieceProgram& GlPipe::program(bool lens, bool weight_in_alpha) {
    PieceProgram& p = m_depth ? m_depth_program : m_programs[lens][weight_in_alpha];
    if (!p.id) {
        FragmentVariant v;
        v.filtered = m_filtered;
        v.weight_in_alpha = weight_in_alpha && !m_depth;
        v.basis = m_basis;
        v.single_slab = m_light_field.slab_count() == 1;
        v.lens = lens && !m_depth;
        v.depth = m_depth;
        p.id = link_gl_program(gl_piece_vertex_shader, gl_piece_fragment_shader(v).c_str(), "gl");
        // Looked up once: a frame sets them all (a name the compiler dropped is -1, which glUniform ignores).
        auto loc = [&](const char* name) { return glGetUniformLocation(p.id, name); };
        p.slab_count = loc("u_slab_count"), p.r0 = loc("u_r0"), p.dx = loc("u_dx"), p.dy = loc("u_dy");
        p.st_map = loc("u_st_map"), p.uv_map = loc("u_uv_map"), p.grid = loc("u_grid"), p.tiles = loc("u_tiles");
        p.eye_sees = loc("u_eye_sees"), p.texels = loc("u_texels"), p.aperture_scale = loc("u_aperture_scale");
        p.lens_uv = loc("u_lens_uv"), p.lens_node = loc("u_lens_node");
        p.depths = loc("u_depths"), p.film_ray = loc("u_film_ray"), p.film_depth = loc("u_film_depth");
        p.st_step = loc("u_st_step"), p.uv_step = loc("u_uv_step"), p.depth_rule = loc("u_depth_rule");
    }
    return p;
}

void GlPipe::set_frame_uniforms(const PieceProgram& p, const std::vector<SlabRaySetup>& setups) {
    const int n = m_light_field.slab_count();
    float r0[max_slabs][3] = {}, dx[max_slabs][3] = {}, dy[max_slabs][3] = {};
    float st[max_slabs][4] = {}, uv[max_slabs][4] = {};
    GLint grid[max_slabs][4] = {}, tiles[max_slabs][4] = {}, sees[max_slabs] = {};
    float lens_uv[max_slabs][4] = {}, lens_node[max_slabs][2] = {};
    float aperture_scale = 1;
    for (int s = 0; s < n; ++s) {
        // rt's set-up, so both methods see the same float ray per pixel.
        const SlabRaySetup& r = setups[std::size_t(s)];
        for (int a = 0; a < 3; ++a) {
            r0[s][a] = r.r0[a];
            dx[s][a] = r.dx[a];
            dy[s][a] = r.dy[a];
        }
        const float st_map[4] = {r.sigma_a, r.sigma_b, r.tau_a, r.tau_b}, uv_map[4] = {r.mu_a, r.mu_b, r.nu_a, r.nu_b};
        std::copy(st_map, st_map + 4, st[s]);
        std::copy(uv_map, uv_map + 4, uv[s]);
        grid[s][0] = r.ns, grid[s][1] = r.nt, grid[s][2] = r.nu, grid[s][3] = r.nv;
        // The lens (the program is specialised to it): the same per-node UV coefficients rt's kernel reads
        // (focal_surface.h via slab_ray_setup.h).
        aperture_scale = r.aperture_scale;
        const float lens_map[4] = {r.lens_mu_a, r.lens_mu_b, r.lens_nu_a, r.lens_nu_b};
        std::copy(lens_map, lens_map + 4, lens_uv[s]);
        lens_node[s][0] = r.lens_mu_node, lens_node[s][1] = r.lens_nu_node;
        const TileGrid &ug = m_layout.u_grid(s), &vg = m_layout.v_grid(s);
        tiles[s][0] = ug.size, tiles[s][1] = vg.size, tiles[s][2] = ug.count, tiles[s][3] = vg.count;
        sees[s] = r.eye_can_see ? 1 : 0;
    }
    glUniform1i(p.slab_count, n);
    glUniform3fv(p.r0, n, &r0[0][0]);
    glUniform3fv(p.dx, n, &dx[0][0]);
    glUniform3fv(p.dy, n, &dy[0][0]);
    glUniform4fv(p.st_map, n, &st[0][0]);
    glUniform4fv(p.uv_map, n, &uv[0][0]);
    glUniform4iv(p.grid, n, &grid[0][0]);
    glUniform4iv(p.tiles, n, &tiles[0][0]);
    glUniform1iv(p.eye_sees, n, sees);
    glUniform1i(p.texels, 0);
    glUniform1f(p.aperture_scale, aperture_scale);
    glUniform4fv(p.lens_uv, n, &lens_uv[0][0]);
    glUniform2fv(p.lens_node, n, &lens_node[0][0]);
    if (!m_depth) return;
    float st_step[max_slabs][4] = {}, uv_step[max_slabs][4] = {}, rule[max_slabs][3] = {};
    for (int s = 0; s < n; ++s) {
        const SlabGeometry& g = m_geometries[std::size_t(s)];
        const float st_map[4] = {float(g.st.x0), float(g.st.width() / (g.ns - 1)), float(g.st.y0),
                                 float(g.st.height() / (g.nt - 1))};
        const float uv_map[4] = {float(g.uv.x0), float(g.uv.width() / g.nu), float(g.uv.y0),
                                 float(g.uv.height() / g.nv)};
        std::copy(st_map, st_map + 4, st_step[s]);
        std::copy(uv_map, uv_map + 4, uv_step[s]);
        rule[s][0] = float(g.st_z);
        rule[s][1] = float(depth_rule::same_surface * g.st_z);
        rule[s][2] = float(depth_rule::far_limit(g));
    }
    glUniform4fv(p.st_step, n, &st_step[0][0]);
    glUniform4fv(p.uv_step, n, &uv_step[0][0]);
    glUniform3fv(p.depth_rule, n, &rule[0][0]);
    glUniform1i(p.depths, 1);
    glUniform1i(p.film_ray, 2);
    glUniform1i(p.film_depth, 3);
}

std::int64_t GlPipe::TextureRect::key() const {
    return (std::int64_t(block_bytes) << 56) | (std::int64_t(width) << 28) | height;
}

std::int64_t GlPipe::TextureRect::bytes() const {
    if (!block_bytes) return std::int64_t(width) * height * std::int64_t(sizeof(Rgba8));
    return std::int64_t(bc1_blocks_along(width)) * bc1_blocks_along(height) * block_bytes;
}

GlPipe::TextureRect GlPipe::texture_rect(const TilePiece& p) const {
    TextureRect r{p.stored_x0, p.stored_y0, p.stored_w, p.stored_h, 0};
    const S3tcBlocks& blocks = m_light_field.slab(p.slab).s3tc_blocks();
    if (!m_s3tc || !blocks.bytes) return r;
    // Whole blocks: a compressed texture's sub-images start on block boundaries (the image's own edge may cut one).
    const SlabGeometry& g = m_geometries[p.slab];
    const int b = bc1_block_side;
    const int x1 = std::min((p.stored_x0 + p.stored_w + b - 1) / b * b, g.nu);
    const int y1 = std::min((p.stored_y0 + p.stored_h + b - 1) / b * b, g.nv);
    r.x0 = p.stored_x0 / b * b, r.y0 = p.stored_y0 / b * b;
    r.width = x1 - r.x0, r.height = y1 - r.y0;
    r.block_bytes = blocks.block_bytes;
    return r;
}

void GlPipe::upload(int slot, const TilePiece& p, const TextureRect& r) {
    const GLuint tex = m_textures[std::size_t(slot)];
    glBindTexture(GL_TEXTURE_2D, tex);
    const GLenum s3tc_format =
        r.block_bytes == 16 ? GL_COMPRESSED_RGBA_S3TC_DXT5_EXT : GL_COMPRESSED_RGBA_S3TC_DXT1_EXT;
    const std::int64_t size = r.key();
    if (m_texture_size[std::size_t(slot)] != size) {
        const GLint filter = m_filtered ? GL_LINEAR : GL_NEAREST;
        if (r.block_bytes)
            glCompressedTexImage2D(GL_TEXTURE_2D, 0, s3tc_format, r.width, r.height, 0, GLsizei(r.bytes()), nullptr);
        else
            glTexImage2D(GL_TEXTURE_2D, 0, m_filtered ? GL_RGBA8 : GL_RGBA8UI, r.width, r.height, 0,
                         m_filtered ? GL_RGBA : GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        m_texture_size[std::size_t(slot)] = size;
    }
    const SlabGeometry& g = m_geometries[p.slab];
    if (r.block_bytes) {
        // The tile's block rows, gathered from the node's [ceil(nv/4)][ceil(nu/4)] blocks.
        const S3tcBlocks& blocks = m_light_field.slab(p.slab).s3tc_blocks();
        const std::size_t per_row = std::size_t(bc1_blocks_along(g.nu)) * std::size_t(r.block_bytes);
        const std::size_t node = std::size_t(p.k) * g.ns + std::size_t(p.i);
        const std::uint8_t* image = blocks.bytes->data() + node * per_row * std::size_t(bc1_blocks_along(g.nv));
        const std::size_t row_bytes = std::size_t(bc1_blocks_along(r.width)) * std::size_t(r.block_bytes);
        const int rows = bc1_blocks_along(r.height);
        m_staging.resize(row_bytes * std::size_t(rows));
        for (int row = 0; row < rows; ++row)
            std::memcpy(m_staging.data() + std::size_t(row) * row_bytes,
                        image + std::size_t(r.y0 / bc1_block_side + row) * per_row +
                            std::size_t(r.x0 / bc1_block_side) * std::size_t(r.block_bytes),
                        row_bytes);
        glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, r.width, r.height, s3tc_format, GLsizei(m_staging.size()),
                                  m_staging.data());
        return;
    }
    // Straight from the node image: rows of nu texels, the tile a sub-rectangle of them.
    const Rgba8* image = m_light_field.slab(p.slab).node_image(p.i, p.k);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, g.nu);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, r.width, r.height, m_filtered ? GL_RGBA : GL_RGBA_INTEGER, GL_UNSIGNED_BYTE,
                    image + std::size_t(r.y0) * g.nu + r.x0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

void GlPipe::upload_depth(int slot, const TilePiece& p, const TextureRect& r) {
    glBindTexture(GL_TEXTURE_2D, m_depth_textures[std::size_t(slot)]);
    // Allocated to the piece's rectangle where the slot's colour texture is (upload() follows and records it).
    if (m_texture_size[std::size_t(slot)] != r.key()) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, r.width, r.height, 0, GL_RED, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    }
    const SlabGeometry& g = m_geometries[p.slab];
    const Slab& slab = m_light_field.slab(p.slab);
    m_depth_staging.assign(std::size_t(r.width) * std::size_t(r.height), 0.0f);
    // A slab without depth maps: depth 0 everywhere, as its film rays' (so every tap is on the surface and none
    // occluded: the plain reconstruction, as rt's depth path gives there).
    const float* depth = slab.has_depth() ? slab.node_depth(p.i, p.k) : nullptr;
    for (int y = 0; depth && y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const float z = depth[std::size_t(r.y0 + y) * std::size_t(g.nu) + std::size_t(r.x0 + x)];
            m_depth_staging[std::size_t(y) * std::size_t(r.width) + std::size_t(x)] = std::isnan(z) ? gl_miss_depth : z;
        }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, r.width, r.height, GL_RED, GL_FLOAT, m_depth_staging.data());
}

PartialImage GlPipe::render(const Camera& camera, bool weight_in_alpha, TexelStats& stats, const DepthFilm* film) {
    if (weight_in_alpha && !(m_opaque && m_filtered)) fail("gl: pipe {} renders no weight in alpha", m_pipe);
    if (m_depth && (!film || film->width != camera.width || film->height != camera.height))
        fail("gl: pipe {}'s depth path has no depth film of the frame's size", m_pipe);
    if (m_depth && weight_in_alpha) fail("gl: pipe {}'s depth path keeps its weights apart", m_pipe);
    resize(camera.width, camera.height);
    const std::vector<TilePiece> pieces =
        visible_tile_pieces(m_geometries, m_layout, camera, m_basis, m_assignment, m_pipe);
    TexelStats planned;
    const std::vector<CacheStep> steps = m_cache.plan_frame(pieces, planned);

    // Vertices of every piece in draw order: each convex polygon as a triangle fan, in clip space.
    std::vector<Projection> projections;
    std::vector<VertexIndices> indices;
    std::vector<SlabRaySetup> setups; // rt's per-slab set-up: the uniforms, and the lens of the varyings
    for (const SlabGeometry& g : m_geometries) {
        projections.emplace_back(slab_camera(g, camera));
        setups.push_back(make_slab_ray_setup(g, camera));
        if (m_filtered) indices.emplace_back(g, camera, setups.back()); // the exact fragment needs no varyings
    }
    std::vector<PieceVertex> vertices;
    std::vector<GLint> first;
    std::vector<TextureRect> rects; // per step
    for (const CacheStep& st : steps) {
        const TilePiece& p = pieces[st.piece];
        const SlabGeometry& g = m_geometries[p.slab];
        const TextureRect& rect = rects.emplace_back(texture_rect(p));
        first.push_back(GLint(vertices.size()));
        auto vertex = [&](int n) {
            const double a = p.polygon[n][0], b = p.polygon[n][1]; // (sigma, tau), or (mu, nu) on the UV plane
            const Vec3 at =
                p.on_uv
                    ? Vec3{g.uv.x0 + (a + 0.5) * g.uv.width() / g.nu, g.uv.y0 + (b + 0.5) * g.uv.height() / g.nv, 0.0}
                    : Vec3{g.st.x0 + a * g.st.width() / (g.ns - 1), g.st.y0 + b * g.st.height() / (g.nt - 1), g.st_z};
            const auto c = projections[p.slab].clip(at);
            PieceVertex v{
                {c[0], c[1], c[2], c[3]}, {p.slab, p.i, p.k, 0}, {p.tx, p.ty, p.stored_x0, p.stored_y0}, {}, {}, {}};
            if (m_filtered) {
                if (p.on_uv)
                    indices[p.slab].at_uv(a, b, p.i, p.k, v.ray, v.lookup);
                else
                    indices[p.slab].at(a, b, p.i, p.k, v.ray, v.lookup);
                v.texture[0] = float((double(v.lookup[0]) - rect.x0 + 0.5) / rect.width);
                v.texture[1] = float((double(v.lookup[1]) - rect.y0 + 0.5) / rect.height);
            }
            vertices.push_back(v);
        };
        for (int n = 1; n + 1 < p.vertex_count; ++n) {
            vertex(0);
            vertex(n);
            vertex(n + 1);
        }
    }
    first.push_back(GLint(vertices.size()));

    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    glViewport(0, 0, m_width, m_height);
    const float zero[4] = {0, 0, 0, 0};
    const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
    const int targets = m_depth ? 4 : weight_in_alpha ? 1 : 2;
    glDrawBuffers(targets, buffers);
    for (int t = 0; t < targets; ++t) glClearBufferfv(GL_COLOR, t, zero);
    if (m_depth) {
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, m_film_ray);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, m_width, m_height, GL_RGBA, GL_FLOAT, film->ray.data());
        glActiveTexture(GL_TEXTURE3);
        glBindTexture(GL_TEXTURE_2D, m_film_depth);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, m_width, m_height, GL_RGBA, GL_FLOAT, film->depth.data());
    }
    const PieceProgram& program = this->program(camera.has_lens(), weight_in_alpha);
    glUseProgram(program.id);
    set_frame_uniforms(program, setups);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(PieceVertex)), vertices.data(), GL_STREAM_DRAW);
    glActiveTexture(GL_TEXTURE0);
    // Used and uploaded texels are counted here, from what is actually drawn and sent, not taken from the plan.
    std::int64_t drawn = 0, sent = 0, sent_bytes = 0;
    for (std::size_t n = 0; n < steps.size(); ++n) {
        const TilePiece& p = pieces[steps[n].piece];
        if (steps[n].upload) {
            const TextureRect& rect = rects[n];
            if (m_depth) {
                glActiveTexture(GL_TEXTURE1);
                upload_depth(steps[n].slot, p, rect);
                sent_bytes += std::int64_t(rect.width) * rect.height * std::int64_t(sizeof(float));
                glActiveTexture(GL_TEXTURE0);
            }
            upload(steps[n].slot, p, rect);
            sent += std::int64_t(rect.width) * rect.height;
            sent_bytes += rect.bytes();
        } else {
            if (m_depth) {
                glActiveTexture(GL_TEXTURE1);
                glBindTexture(GL_TEXTURE_2D, m_depth_textures[std::size_t(steps[n].slot)]);
                glActiveTexture(GL_TEXTURE0);
            }
            glBindTexture(GL_TEXTURE_2D, m_textures[std::size_t(steps[n].slot)]);
        }
        glDrawArrays(GL_TRIANGLES, first[n], first[n + 1] - first[n]);
        drawn += p.own_texels;
    }
    stats.used += double(drawn) / texels_per_megatexel;
    stats.uploaded += double(sent) / texels_per_megatexel;
    stats.uploaded_mib += double(sent_bytes) / (1024.0 * 1024.0);
    stats.bound += planned.bound;
    stats.added += planned.added;
    stats.dropped += planned.dropped;

    // Read back into the next pixel buffer (its previous frame has been composited by now) and map it.
    const int b = m_next_pbo;
    m_next_pbo = 1 - m_next_pbo;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, m_pbo[b]);
    if (m_mapped[b]) glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    m_mapped[b] = false;
    // Planes one after another: colour (4 floats a pixel), weight (1), and on the depth path the front pair.
    const std::size_t pixels = std::size_t(m_width) * std::size_t(m_height);
    const std::size_t offset[4] = {0, pixels * 4, pixels * 5, pixels * 9};
    for (int t = 0; t < targets; ++t) {
        glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + t));
        glReadPixels(0, 0, m_width, m_height, t % 2 ? GL_RED : GL_RGBA, GL_FLOAT,
                     reinterpret_cast<void*>(offset[t] * sizeof(float)));
    }
    const std::size_t bytes = pixels * (m_depth ? 10 : weight_in_alpha ? 4 : 5) * sizeof(float);
    const auto* data =
        static_cast<const float*>(glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(bytes), GL_MAP_READ_BIT));
    if (!data) fail("gl: mapping the read-back buffer failed (GL error 0x{:x})", unsigned(glGetError()));
    m_mapped[b] = true;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    PartialImage partial{data, weight_in_alpha ? nullptr : data + offset[1], nullptr, nullptr, m_width, m_height};
    if (m_depth) partial.front_color = data + offset[2], partial.front_weight = data + offset[3];
    return partial;
}

} // namespace lumigraph::detail
