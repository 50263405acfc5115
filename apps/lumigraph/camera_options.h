// SPDX-License-Identifier: MIT
// The camera options every camera-taking subcommand accepts: --camera FILE or --eye/--look-at/--up/--fov/--size.
#pragma once

#include "lumigraph/core/camera.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lumigraph::cli {

struct CameraOptions {
    std::string camera_file;
    std::string eye, look_at, up = "0,1,0";
    double fov_deg = 36.0;
    std::string size;

    /// Adds the options to `cmd`.
    void add_to(CLI::App& cmd);
    /// True if any camera was given.
    bool given() const { return !camera_file.empty() || !eye.empty(); }
    /// The camera the options describe; throws lumigraph::Error naming the bad option.
    Camera resolve() const;
};

/// The lens (camera.h): --focal-plane Z (slab space) and --aperture A (ST node spacings). Where given they replace what
/// a camera file or path says; where not, the cameras keep theirs (0 for --eye/--look-at cameras).
struct LensOptions {
    double focal_plane_z = 0, aperture = 0;
    CLI::Option* focal_plane_option = nullptr;
    CLI::Option* aperture_option = nullptr;

    void add_to(CLI::App& cmd);
    /// Sets the given options on every camera; throws lumigraph::Error naming the option if a value is out of range.
    void apply(std::vector<Camera>& cameras) const;
};

} // namespace lumigraph::cli
