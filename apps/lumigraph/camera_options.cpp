// SPDX-License-Identifier: MIT
// Parsing of the shared camera options.
#include "camera_options.h"
#include "option_values.h"

#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace lumigraph::cli {
namespace {

Vec3 parse_vec3(const std::string& text, const char* option) {
    double v[3];
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (int i = 0; i < 3; ++i) {
        auto [next, ec] = std::from_chars(p, end, v[i]);
        if (ec != std::errc() || !std::isfinite(v[i]))
            fail("{} '{}': expected x,y,z (three finite numbers)", option, text);
        p = next;
        if (i < 2) {
            if (p == end || *p != ',') fail("{} '{}': expected x,y,z (three finite numbers)", option, text);
            ++p;
        }
    }
    if (p != end) fail("{} '{}': expected x,y,z (three finite numbers)", option, text);
    return {v[0], v[1], v[2]};
}

} // namespace

void CameraOptions::add_to(CLI::App& cmd) {
    cmd.add_option("--camera", camera_file, "camera JSON file")->check(CLI::ExistingFile);
    cmd.add_option("--eye", eye, "eye position x,y,z (world space)");
    cmd.add_option("--look-at", look_at, "point looked at x,y,z (world space)");
    cmd.add_option("--up", up, "up vector x,y,z")->capture_default_str();
    cmd.add_option("--fov", fov_deg, "vertical field of view in degrees")->capture_default_str();
    cmd.add_option("--size", size, "image size WxH");
}

Camera CameraOptions::resolve() const {
    if (!camera_file.empty()) {
        if (!eye.empty() || !look_at.empty()) fail("give either --camera or --eye/--look-at, not both");
        return read_camera_file(camera_file);
    }
    if (eye.empty() || look_at.empty() || size.empty())
        fail("a camera needs --camera FILE or --eye, --look-at and --size");
    const auto [w, h] = count_pair_option(size, "--size", 1, max_image_side, "512x512");
    if (!(fov_deg >= min_fov_deg && fov_deg < 180)) fail("--fov {} is outside [{}, 180)", fov_deg, min_fov_deg);
    const Vec3 e = parse_vec3(eye, "--eye"), t = parse_vec3(look_at, "--look-at"), u = parse_vec3(up, "--up");
    Camera c;
    try {
        c = Camera::look_at(e, t, u, fov_deg, w, h);
        c.validate("camera");
    } catch (const Error& err) {
        fail("--eye {} --look-at {} --up {} --fov {}: {}", eye, look_at, up, fov_deg, err.what());
    }
    return c;
}

void LensOptions::add_to(CLI::App& cmd) {
    focal_plane_option =
        cmd.add_option("--focal-plane", focal_plane_z,
                       "focal plane z in slab space: each node looks up the UV plane through the ray's "
                       "point on it (0 = the UV plane, as without it)");
    aperture_option = cmd.add_option("--aperture", aperture,
                                     fmt::format("widen the ST basis by this many node spacings, still a partition of "
                                                 "unity (0 = the basis as it is, else 1..{})",
                                                 max_aperture));
}

void LensOptions::apply(std::vector<Camera>& cameras) const {
    const bool focal = focal_plane_option && focal_plane_option->count() > 0;
    const bool widen = aperture_option && aperture_option->count() > 0;
    if (focal && !std::isfinite(focal_plane_z)) fail("--focal-plane {}: must be a finite number", focal_plane_z);
    if (widen && !(aperture == 0 || (aperture >= 1 && aperture <= max_aperture)))
        fail("--aperture {}: must be 0 (the basis as it is) or in [1, {}] ST node spacings", aperture, max_aperture);
    for (Camera& c : cameras) {
        if (focal) c.focal_plane_z = focal_plane_z;
        if (widen) c.aperture = aperture;
    }
}

} // namespace lumigraph::cli
