// SPDX-License-Identifier: MIT
// The gl method's options.
#include "lumigraph/render/tiled/gl_options.h"

namespace lumigraph {

std::vector<OptionSpec> GlOptions::specs() {
    const GlOptions d;
    using K = OptionSpec::Kind;
    return {
        {"pipes", "gl: render contexts, one thread each", K::integer, double(d.pipes), 1, 64},
        {"tiles", "gl: UV tiles per node image side", K::integer, double(d.tiles), 1, 256},
        {"cache-mb", "gl: texture cache budget per pipe, MiB", K::real, d.cache_mb, 1, 65536},
        {"max-textures", "gl: texture objects per pipe, at most", K::integer, double(d.max_texture_objects), 1, 65536},
        {"texture-filter",
         "gl: 1 = interpolated indices and the texture unit's bilinear UV filter, 0 = rt's exact path", K::flag,
         double(d.texture_filter), 0, 1},
        {"s3tc-textures",
         "gl, texture-filter 1: 1 = upload a BC1/BC3 light field's blocks as compressed textures, 0 = its decoded "
         "samples",
         K::flag, double(d.s3tc_textures), 0, 1}};
}

GlOptions GlOptions::from(const MethodOptions& values) {
    const MethodOptions v = resolve_method_options("gl", specs(), values);
    GlOptions o;
    o.pipes = v.get_int("pipes");
    o.tiles = v.get_int("tiles");
    o.cache_mb = v.get("cache-mb");
    o.max_texture_objects = v.get_int("max-textures");
    o.texture_filter = v.get_flag("texture-filter");
    o.s3tc_textures = v.get_flag("s3tc-textures");
    return o;
}

MethodOptions GlOptions::values() const {
    MethodOptions v;
    v.set("pipes", pipes);
    v.set("tiles", tiles);
    v.set("cache-mb", cache_mb);
    v.set("max-textures", max_texture_objects);
    v.set("texture-filter", texture_filter ? 1 : 0);
    v.set("s3tc-textures", s3tc_textures ? 1 : 0);
    return v;
}

} // namespace lumigraph
