// SPDX-License-Identifier: MIT
// `lumigraph gl-info [--json]`: vendor, renderer, version and limits of the headless OpenGL context `gl` uses.
#include "commands.h"

#include "lumigraph/core/error.h"
#ifdef LUMIGRAPH_WITH_GL
#include "lumigraph/render/gl/egl_context.h"
#endif

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <memory>

namespace lumigraph::cli {
namespace {

void run_gl_info([[maybe_unused]] bool json) {
#ifdef LUMIGRAPH_WITH_GL
    const GlInfo i = query_gl_info();
    if (json) {
        const nlohmann::json j = {{"platform", i.platform},
                                  {"egl_vendor", i.egl_vendor},
                                  {"egl_version", i.egl_version},
                                  {"egl_devices", i.egl_devices},
                                  {"vendor", i.vendor},
                                  {"renderer", i.renderer},
                                  {"version", i.version},
                                  {"glsl_version", i.glsl_version},
                                  {"max_texture_size", i.max_texture_size},
                                  {"max_texture_units", i.max_texture_units},
                                  {"max_color_attachments", i.max_color_attachments},
                                  {"max_viewport", {i.max_viewport_width, i.max_viewport_height}},
                                  {"s3tc", i.s3tc}};
        fmt::print("{}\n", j.dump(1));
        return;
    }
    fmt::print("EGL platform:    {}\nEGL:             {} {} ({} device{})\n", i.platform, i.egl_vendor, i.egl_version,
               i.egl_devices, i.egl_devices == 1 ? "" : "s");
    fmt::print("vendor:          {}\nrenderer:        {}\nversion:         {}\nGLSL:            {}\n", i.vendor,
               i.renderer, i.version, i.glsl_version);
    fmt::print(
        "max texture:     {}\ntexture units:   {}\ncolor targets:   {}\nmax viewport:    {}x{}\nS3TC textures:   {}\n",
        i.max_texture_size, i.max_texture_units, i.max_color_attachments, i.max_viewport_width, i.max_viewport_height,
        i.s3tc ? "yes" : "no");
#else
    fail("gl-info: this build has no OpenGL (configure with -DLUMIGRAPH_WITH_GL=ON)");
#endif
}

} // namespace

void add_gl_info_command(CLI::App& app) {
    auto json = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("gl-info", "print the headless OpenGL context's vendor, renderer and limits");
    cmd->add_flag("--json", *json, "print JSON");
    cmd->callback([json] { run_gl_info(*json); });
}

} // namespace lumigraph::cli
